#!/usr/bin/env bash
# Installs what MoT needs on Debian 12 when any of it is missing; safe to rerun (does nothing when all is there):
#   - Debian packages (the C++ build, Python, the browser test's chromium, clang-14 for the fuzz preset, node and
#     npm when no node is installed);
#   - the PyPI packages of requirements.txt (MuJoCo 3: its C library and headers come with its wheel; pybind11's
#     headers for the Python module; Pinocchio, a test reference), every one pinned, into the project's virtual environment .venv (only when the file
#     changed since the last install);
#   - the replay viewer's npm packages (three, esbuild, puppeteer-core), pinned by viewer/package-lock.json,
#     into viewer/node_modules (`npm ci`, only when the lock file changed since the last install).
set -euo pipefail
cd "$(dirname "$0")/.."
pkgs=(cmake g++ make pkg-config libeigen3-dev liburdfdom-dev libtinyxml2-dev libyaml-cpp-dev
      libcli11-dev libqhull-dev libassimp-dev libgtest-dev libgmock-dev libbenchmark-dev libalglib-dev libmatio-dev nlohmann-json3-dev libfcl-dev
      python3-dev python3-venv python3-numpy python3-matplotlib python3-pytest chromium
      clang-14 libclang-rt-14-dev)  # the fuzz preset: clang and its libFuzzer/ASan/UBSan runtimes
command -v node >/dev/null 2>&1 && command -v npm >/dev/null 2>&1 || pkgs+=(nodejs npm)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "MoT: installing Debian packages: ${missing[*]}"
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The PyPI packages, into .venv (Debian's python3: the one first on PATH may be another build).
if [[ ! -x .venv/bin/python ]]; then
  echo "MoT: creating the virtual environment .venv"
  /usr/bin/python3 -m venv .venv
fi
stamp=.venv/.mot-requirements
if ! cmp -s requirements.txt "$stamp" 2>/dev/null; then
  echo "MoT: installing the PyPI packages of requirements.txt into .venv"
  .venv/bin/python -m pip install --disable-pip-version-check --no-deps -q -r requirements.txt
  .venv/bin/python -m pip check --disable-pip-version-check >/dev/null
  cp requirements.txt "$stamp"
fi

# The viewer's packages: reinstalled when package-lock.json differs from the one node_modules was made from.
stamp=viewer/node_modules/.mot-lock
if ! cmp -s viewer/package-lock.json "$stamp" 2>/dev/null; then
  echo "MoT: installing the replay viewer's npm packages (npm ci in viewer/)"
  (cd viewer && npm ci --no-audit --no-fund --loglevel=error)
  cp viewer/package-lock.json "$stamp"
fi

#!/usr/bin/env bash
# Installs MoT's Debian 12 packages when any is missing; safe to rerun (does nothing when all are there).
set -euo pipefail
pkgs=(cmake g++ make pkg-config libeigen3-dev libmujoco-dev liburdfdom-dev libtinyxml2-dev libyaml-cpp-dev
      libqhull-dev libgtest-dev libgmock-dev libbenchmark-dev libalglib-dev libmatio-dev
      pybind11-dev python3-dev python3-numpy python3-matplotlib python3-pytest)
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

#!/usr/bin/env bash
# The main job: installs the Debian packages, builds Release, and reproduces the founding paper's two use
# cases from their YAML files (examples/squat.yaml, examples/two_rocks.yaml) with the `mot` command, into one
# folder (default out/demo): the squat under eHQP and iHQP (logs as CSV and .mat, the knee against its limit
# and CoM tracking as PNG) and COMAN on two rocks (the contact-wrench table, with and without friction cones).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target mot_app
mot=build/release/apps/mot
models=$(cd ../shared/models && pwd)
mkdir -p "$out"

echo "=== the model: mot info (COMAN, floating base) ==="
"$mot" info "$models/coman/coman_floating_base.urdf" --srdf "$models/coman/coman_floating_base.srdf" | tee "$out/coman_info.txt"

echo && echo "=== use case 1: whole-body velocity IK, the squat (examples/squat.yaml) ==="
for solver in eHQP iHQP; do
  dir="$out/$(echo "$solver" | tr 'A-Z' 'a-z')"
  echo "--- $solver"
  # exit code 3 means some solve was not Optimal: the summary says which; the demo goes on
  "$mot" run examples/squat.yaml --solver "$solver" --out "$dir" --mat --joints LKneeSag,RKneeSag || [[ $? -eq 3 ]]
done
/usr/bin/python3 examples/plot_squat.py "$out"

echo && echo "=== use case 2: contact forces, COMAN on two rocks (examples/two_rocks.yaml) ==="
{
  echo "--- iHQP, (CoM) << (FrictionCones + WrenchLimits)"
  "$mot" run examples/two_rocks.yaml --out "$out/two_rocks"
  echo "--- eHQP, (CoM) without cones"
  "$mot" run examples/two_rocks.yaml --solver eHQP --stack CoM --out "$out/two_rocks_without_cones"
} | tee "$out/two_rocks.txt"

echo && echo "MoT demo: the paper's figures and tables are in $(cd "$out" && pwd)"
find "$out" -maxdepth 2 -type f \( -name '*.png' -o -name '*.txt' -o -name '*wrenches.csv' \) | sort

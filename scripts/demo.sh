#!/usr/bin/env bash
# The main job: installs the Debian packages, builds Release, and reproduces the founding paper's two use
# cases into one folder (default out/demo): the COMAN squat under eHQP and iHQP (knee vs its limit, CoM
# tracking: CSV + PNG) and COMAN on two rocks (the contact-wrench table).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target mot_app example_squat example_two_rocks
models=$(cd ../shared/models && pwd)
mkdir -p "$out"
bin=build/release
echo "=== the model: mot info (COMAN, floating base) ==="
"$bin/apps/mot" info "$models/coman/coman_floating_base.urdf" --srdf "$models/coman/coman_floating_base.srdf" | tee "$out/coman_info.txt"
echo
echo "=== use case 1: whole-body velocity IK, the squat (eHQP vs iHQP) ==="
"$bin/examples/squat" "$out" "$models"
/usr/bin/python3 examples/plot_squat.py "$out"
echo
echo "=== use case 2: contact force optimisation, COMAN on two rocks ==="
"$bin/examples/two_rocks" "$models" | tee "$out/two_rocks.txt"
echo
echo "MoT demo: results in $(cd "$out" && pwd)"
ls -1 "$out"

#!/usr/bin/env bash
# The main job: installs the Debian packages, builds Release, and reproduces the founding paper's two use
# cases from their YAML files with the `mot` command, into one folder (default out/demo):
#  - the squat: the paper's stack (examples/squat_paper.yaml) under eHQP and iHQP, and the robot stack
#    (examples/squat.yaml: acceleration and viability limits, smooth) with `mot run` and in MuJoCo's physics
#    with `mot sim`, the paper's stack in `mot sim` too; logs as CSV and .mat, the knee against its limit and
#    CoM tracking as PNG, the summaries (smoothness, falls, slip, tracking) in squat.txt;
#  - COMAN on two rocks (the contact-wrench table, with and without friction cones);
#  - COMAN's left hand reaching across its body in mot sim, SelfCollision keeping it off the trunk;
#  - COMAN standing while its left hand is pushed down (examples/push_hand.yaml): the simulated force-torque
#    sensor feels it, CartesianAdmittance gives way by F/K and comes back;
#  - torque-controlled COMAN from a problem file (examples/torque_squat.yaml, `variables: inverse_dynamics`) in
#    mot sim: the squat into the knee limits on MuJoCo's motors (torque_squat.txt, torque_squat/);
#  - torque-controlled COMAN in MuJoCo (examples/torque_control.cpp): inverse dynamics x = [q̈ ; wrenches],
#    the torques to the motors: standing, the squat into the knee limits, the paper's two rocks with and without friction
#    cones (torque_control.txt, torque_control.png, torque_<run>.csv);
#  - public robots as their projects ship them, in mot sim (public_robots.txt): Unitree G1 (Menagerie's MJCF)
#    squatting into its ankle limits and reaching with a hand under the velocity stack, squatting under the
#    torque stack; H1 standing on its 5-joint legs under the torque stack; PAL Talos (example-robot-data's URDF,
#    its mesh feet) squatting; Unitree Go1 standing on its
#    four point feet under the torque stack; KUKA iiwa 14 reaching around a box (CollisionAvoidance);
#  - a 3-D replay of every run in the browser (one self-contained HTML page each, `--html`); the ones to open
#    first are copied to the top: squat.html (the robot stack in mot sim), two_rocks.html, reach_across.html,
#    push_hand.html.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target mot_app mot_viewer example_torque_control mot_python
mot=build/release/apps/mot
models=$(cd ../shared/models && pwd)
mkdir -p "$out"

echo "=== the model: mot info (COMAN, floating base) ==="
"$mot" info "$models/coman/coman_floating_base.urdf" --srdf "$models/coman/coman_floating_base.srdf" | tee "$out/coman_info.txt"

echo && echo "=== use case 1: whole-body velocity IK, the squat ==="
# exit code 3: some solve was not Optimal; 4: the simulation stopped (diverged or fell). The summary says
# which, and the demo goes on: the paper's stack is expected to chatter.
run() { "$mot" "$@" --mat --html --joints LKneeSag,RKneeSag || { rc=$?; [[ $rc -eq 3 || $rc -eq 4 ]]; }; }
{
  for solver in eHQP iHQP; do
    echo "--- the paper's stack (examples/squat_paper.yaml), $solver, mot run"
    run run examples/squat_paper.yaml --solver "$solver" --out "$out/paper_$(echo "$solver" | tr 'A-Z' 'a-z')"
  done
  echo "--- the robot stack (examples/squat.yaml), iHQP, mot run"
  run run examples/squat.yaml --out "$out/robot_run"
  echo "--- the robot stack, iHQP, mot sim (MuJoCo physics, position servos, the model from the measured state)"
  run sim examples/squat.yaml --out "$out/robot_sim"
  echo "--- the paper's stack, iHQP, mot sim"
  run sim examples/squat_paper.yaml --out "$out/paper_sim"
} | tee "$out/squat.txt"
/usr/bin/python3 examples/plot_squat.py "$out"

echo && echo "=== use case 2: contact forces, COMAN on two rocks (examples/two_rocks.yaml) ==="
{
  echo "--- iHQP, (CoM) << (FrictionCones + WrenchLimits)"
  "$mot" run examples/two_rocks.yaml --out "$out/two_rocks" --html
  echo "--- eHQP, (CoM) without cones"
  "$mot" run examples/two_rocks.yaml --solver eHQP --stack CoM --out "$out/two_rocks_without_cones" --html
} | tee "$out/two_rocks.txt"

echo && echo "=== self-collision: COMAN reaches across its body (examples/reach_across.yaml), mot sim ==="
run sim examples/reach_across.yaml --out "$out/reach_across" | tee "$out/reach_across.txt"

echo && echo "=== admittance: COMAN's left hand pushed down 15 N (examples/push_hand.yaml), mot sim ==="
run sim examples/push_hand.yaml --out "$out/push_hand" | tee "$out/push_hand.txt"

echo && echo "=== inverse dynamics from a file: COMAN squats into its knee limits on torque motors (examples/torque_squat.yaml), mot sim ==="
run sim examples/torque_squat.yaml --out "$out/torque_squat" | tee "$out/torque_squat.txt"

echo && echo "=== inverse dynamics: torque-controlled COMAN in MuJoCo (examples/torque_control.cpp) ==="
build/release/examples/torque_control "$out" "$models" | tee "$out/torque_control.txt"
/usr/bin/python3 examples/plot_torque.py "$out"

echo && echo "=== public robots as their projects ship them, in mot sim (MJCF: Menagerie; URDF: example-robot-data) ==="
{
  for example in g1_squat g1_reach g1_torque_squat g1_torque_reach h1_torque_stand talos_squat go1_torque_stand iiwa14_reach_around_box; do
    echo "--- examples/$example.yaml"
    "$mot" sim "examples/$example.yaml" --out "$out/$example" --html || { rc=$?; [[ $rc -eq 3 || $rc -eq 4 ]]; }
  done
  for example in g1_squat g1_reach g1_torque_squat g1_torque_reach h1_torque_stand talos_squat go1_torque_stand iiwa14_reach_around_box; do
    echo "--- examples/$example.py: the same from Python (the mot module's user loop)"
    PYTHONPATH=build/release/python MOT_MODELS_DIR="$models" /usr/bin/python3 "examples/$example.py"
  done
} | tee "$out/public_robots.txt"

cp "$out/robot_sim/squat.html" "$out/squat.html"
cp "$out/reach_across/reach_across.html" "$out/reach_across.html"
cp "$out/two_rocks/two_rocks.html" "$out/two_rocks.html"
cp "$out/push_hand/push_hand.html" "$out/push_hand.html"
cp "$out/torque_squat/torque_squat.html" "$out/torque_squat.html"

echo && echo "MoT demo: the paper's figures and tables are in $(cd "$out" && pwd)"
find "$out" -maxdepth 2 -type f \( -name '*.png' -o -name '*.txt' -o -name '*wrenches.csv' \) | sort
echo "3-D replays (open in a browser, no network needed): $out/squat.html $out/two_rocks.html $out/reach_across.html $out/push_hand.html $out/torque_squat.html (and one per run)"

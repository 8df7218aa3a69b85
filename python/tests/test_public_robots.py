# Public robots in MuJoCo's physics from Python loops, on measured quantities:
#  - examples/g1_squat.py, Unitree G1 (Menagerie's MJCF) under the velocity stack: no failed cycle, the feet in
#    contact carrying the robot, |Δv| ≤ a_max·dt, every joint within its range, the CoM down as far as the ankles
#    let it;
#  - examples/h1_torque_stand.py, Unitree H1 under the torque stack: no failed cycle, the CoM within 2 mm, the feet
#    carrying the robot, the joints within their ranges.
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
import g1_squat  # noqa: E402
import h1_torque_stand  # noqa: E402


def test_g1_squats_from_python(models_dir):
    g1_squat.G1 = os.path.join(models_dir, "menagerie", "unitree_g1", "scene.xml")
    r = g1_squat.run(5.0)
    model, sim = r["model"], r["sim"]
    assert r["failed"] == 0
    assert r["max_dv"] <= g1_squat.A_MAX * g1_squat.DT + 1e-9
    assert all(sim.inContact(i) for i in range(2))
    q = sim.q()
    assert np.all(q[7:] >= model.qMin()[7:] - 1e-3) and np.all(q[7:] <= model.qMax()[7:] + 1e-3)
    ankle = model.jointIndexQ("left_ankle_pitch_joint")
    assert q[ankle] - model.qMin()[ankle] < 0.03          # the ankles stop the squat
    assert 0.12 < r["com_drop"] < 0.2
    weight = model.getMass() * 9.81
    assert abs(sim.contactWrench(0)[2] + sim.contactWrench(1)[2] - weight) < 0.05 * weight


def test_h1_stands_under_the_torque_stack_from_python(models_dir):
    h1_torque_stand.H1 = os.path.join(models_dir, "menagerie", "unitree_h1", "scene.xml")
    r = h1_torque_stand.run(3.0)
    model, sim = r["model"], r["sim"]
    assert r["failed"] == 0
    assert r["com_error"] < 2e-3
    assert all(sim.inContact(i) for i in range(2))
    q = sim.q()
    assert np.all(q[7:] >= model.qMin()[7:] - 1e-3) and np.all(q[7:] <= model.qMax()[7:] + 1e-3)
    assert np.linalg.norm(q[:2] - r["q0"][:2]) < 5e-3
    weight = model.getMass() * 9.81
    assert abs(sim.contactWrench(0)[2] + sim.contactWrench(1)[2] - weight) < 0.05 * weight

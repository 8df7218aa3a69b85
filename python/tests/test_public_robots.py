# Public robots in MuJoCo's physics from Python loops (examples/*.py, the twins of the YAML examples), on measured
# quantities: no failed cycle, the feet in contact carrying the robot, |Δv| ≤ a_max·dt under the velocity stack,
# every joint within its range, the CoM and the hands where they were sent, no collision with the box.
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
import g1_reach  # noqa: E402
import g1_squat  # noqa: E402
import g1_torque_reach  # noqa: E402
import g1_torque_squat  # noqa: E402
import go1_torque_stand  # noqa: E402
import h1_torque_stand  # noqa: E402
import iiwa14_reach_around_box  # noqa: E402
import talos_squat  # noqa: E402


def within_ranges(model, q):
    return np.all(q[7:] >= model.qMin()[7:] - 1e-3) and np.all(q[7:] <= model.qMax()[7:] + 1e-3)


def carried(model, sim, contacts=2):
    weight = model.getMass() * 9.81
    return abs(sum(sim.contactWrench(i)[2] for i in range(contacts)) - weight) < 0.05 * weight


def test_g1_squats_into_its_ankle_limits():
    r = g1_squat.run(5.0)
    model, sim = r["model"], r["sim"]
    assert r["failed"] == 0 and r["max_dv"] <= g1_squat.A_MAX * g1_squat.DT + 1e-9
    assert all(sim.inContact(i) for i in range(2)) and carried(model, sim)
    assert within_ranges(model, sim.q())
    ankle = model.jointIndexQ("left_ankle_pitch_joint")
    assert sim.q()[ankle] - model.qMin()[ankle] < 0.03  # the ankles stop the squat
    assert 0.12 < r["com_drop"] < 0.2


def test_g1_reaches_with_its_left_palm():
    r = g1_reach.run(5.0)
    assert r["failed"] == 0 and r["max_dv"] <= g1_squat.A_MAX * g1_squat.DT + 1e-9
    assert r["palm_error"] < 1e-4 and r["palm_worst"] < 2e-3
    assert carried(r["model"], r["sim"])


def test_g1_squats_under_the_torque_stack():
    r = g1_torque_squat.run(5.0)
    assert r["failed"] == 0 and r["com_error"] < 2e-3 and abs(r["com_drop"] - 0.1) < 2e-3
    assert within_ranges(r["model"], r["sim"].q()) and carried(r["model"], r["sim"])


def test_g1_reaches_under_the_torque_stack():
    r = g1_torque_reach.run(5.0)
    assert r["failed"] == 0 and r["palm_error"] < 1e-3 and r["palm_worst"] < 2.5e-3  # the arm's friction: ~1 mm
    assert carried(r["model"], r["sim"])


def test_h1_stands_under_the_torque_stack():
    r = h1_torque_stand.run(3.0)
    model, sim = r["model"], r["sim"]
    assert r["failed"] == 0 and r["com_error"] < 2e-3
    assert all(sim.inContact(i) for i in range(2)) and carried(model, sim)
    assert within_ranges(model, sim.q())
    assert np.linalg.norm(sim.q()[:2] - r["q0"][:2]) < 5e-3


def test_talos_squats_on_its_mesh_feet():
    r = talos_squat.run(5.0)
    model, sim = r["model"], r["sim"]
    assert r["failed"] == 0 and r["max_dv"] <= 20.0 * talos_squat.DT + 1e-9
    assert all(sim.inContact(i) for i in range(2)) and carried(model, sim)
    assert within_ranges(model, sim.q()) and abs(r["com_drop"] - 0.15) < 5e-3


def test_go1_stands_and_crouches_on_four_point_feet():
    r = go1_torque_stand.run(4.0)
    sim = r["sim"]
    assert r["failed"] == 0 and r["com_error"] < 1e-2 and abs(r["com_drop"] - 0.05) < 5e-3
    assert all(sim.inContact(i) for i in range(4))


def test_iiwa14_goes_around_the_box():
    r, free = iiwa14_reach_around_box.run(5.0), iiwa14_reach_around_box.run(5.0, avoid=False)
    assert r["failed"] == 0 and r["closest"] >= 0.03 - 1e-4 and r["flange_error"] < 1e-3
    assert free["closest"] < 0.0  # without the dampers the arm goes through the box

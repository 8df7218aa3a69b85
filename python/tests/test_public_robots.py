# examples/g1_squat.py: Unitree G1 from Menagerie's MJCF squatting in MuJoCo's physics from a Python loop, on
# measured quantities: no failed cycle, the feet in contact carrying the robot, |Δv| ≤ a_max·dt, every joint
# within its range, the CoM down as far as the ankles let it.
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
import g1_squat  # noqa: E402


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

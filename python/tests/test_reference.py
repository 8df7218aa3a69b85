# The founding paper's two problems built with the Python API give the C++ solution to 1e-12: the squat's
# problem file (examples/squat_paper.yaml, held equal to examples/squat_paper.cpp's stack by
# tests/io/equivalence_test.cpp) and the rocks' mot._reference_two_rocks_solution (examples/two_rocks.cpp in C++).
import os

import numpy as np

import mot
from conftest import bent_posture
from mot.constraints.force import ConeLinearization, FrictionCones, WrenchLimits
from mot.constraints.velocity import JointLimits, VelocityLimits
from mot.solvers import Ihqp, IhqpOptions, Status
from mot.tasks.velocity import Cartesian, CoM, Postural


SQUAT_PAPER = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "squat_paper.yaml")


def ramp(t, ramp_time=4.0):
    """examples/squat_paper.cpp's minimum-jerk ramp, same expressions."""
    s = min(max(t / ramp_time, 0.0), 1.0)
    rate = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / ramp_time if t < ramp_time else 0.0
    return 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s, rate


def squat_in_python(models_dir, q_state, t):
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    model.setJointPosition(bent_posture(model))
    model.update()
    lfoot, rfoot = Cartesian(model, "l_sole", name="LFoot"), Cartesian(model, "r_sole", name="RFoot")
    com = CoM(model)
    lwrist, rwrist = Cartesian(model, "l_wrist", "Waist", name="LWrist"), Cartesian(model, "r_wrist", "Waist", name="RWrist")
    posture = Postural(model)
    joint_limits, velocity_limits = JointLimits(model, 0.001), VelocityLimits(model)
    for task in (lfoot, rfoot, lwrist, rwrist):
        task.setLambda(50.0)
    com.setLambda(50.0)
    posture.setLambda(5.0)
    stack = mot.stack.AutoStack(((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits)
    stack.update()
    solver = Ihqp(stack.problem())
    com0 = com.reference()
    s, rate = ramp(t)
    com.setReference(com0 - np.array([0, 0, 0.2 * s]), np.array([0, 0, -0.2 * rate]))
    model.setJointPosition(q_state)
    model.update()
    stack.update()
    return solver.solve(stack.problem())


def squat_from_file(q_state, t):
    """examples/squat_paper.yaml loaded, the CoM reference of time t set, one solve at q_state: (status, v)."""
    problem = mot.io.loadProblem(SQUAT_PAPER)
    com = problem.task("CoM")
    s, rate = ramp(t)
    com.setReference(com.reference() - np.array([0, 0, 0.2 * s]), np.array([0, 0, -0.2 * rate]))
    problem.model().setJointPosition(q_state)
    problem.update()
    return problem.solve()


def test_squat_matches_cpp_at_20_random_configurations(models_dir):
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    rng = np.random.default_rng(20)
    q0 = bent_posture(model)
    optimal = 0
    for k in range(20):
        q = q0.copy()
        q[7:] += rng.uniform(-0.05, 0.05, size=model.nq() - 7)  # around the squat's posture,
        q[7:] = np.clip(q[7:], model.qMin()[7:], model.qMax()[7:])  # inside the limits (else truly infeasible)
        q[:3] += rng.normal(scale=0.01, size=3)
        quat = q[3:7] + rng.normal(scale=0.02, size=4)
        q[3:7] = quat / np.linalg.norm(quat)
        t = rng.uniform(0.0, 0.5)
        status_cpp, v_cpp = squat_from_file(q, t)
        status_py, v_py = squat_in_python(models_dir, q, t)
        assert status_py == status_cpp
        np.testing.assert_allclose(v_py, v_cpp, rtol=0, atol=1e-12)
        optimal += status_py == Status.Optimal
    assert optimal == 20


def test_two_rocks_matches_cpp(models_dir):
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    q = model.neutral()
    q[model.jointIndexQ("LAnkLat")] = np.pi / 4
    q[model.jointIndexQ("RAnkLat")] = -np.pi / 4
    model.setJointPosition(q)
    model.update()
    contacts = mot.force.Contacts(model, ["l_sole", "r_sole"])
    com = mot.tasks.force.CoM(contacts)
    cones = FrictionCones(contacts, 0.5, ConeLinearization.PerAxis)
    limits = WrenchLimits(contacts, 300.0)
    with_cones = mot.stack.AutoStack(com << (cones + limits))
    solver = Ihqp(with_cones, IhqpOptions(regularization=1e-12))
    status, x = solver.solve(with_cones)
    assert status == Status.Optimal
    np.testing.assert_allclose(x, mot._reference_two_rocks_solution(models_dir), rtol=0, atol=1e-12)
    # and it is the physics of the paper: gravity compensated, forces inside the (per-axis) cones
    m_g = model.getMass() * 9.81
    np.testing.assert_allclose(x[2] + x[8], m_g, rtol=1e-9)
    np.testing.assert_allclose(x[[0, 6]].sum(), 0, atol=1e-6)
    for i in range(2):
        f = contacts.localWrench(x, i)[:3]
        assert f[2] > 0 and abs(f[0]) <= 0.5 * f[2] + 1e-6 and abs(f[1]) <= 0.5 * f[2] + 1e-6
    # without the cones, eHQP gives vertical forces (that would slip on the rocks)
    without = mot.stack.AutoStack(mot.stack.Stack(com))
    status_e, xe = mot.solvers.Ehqp(without).solve(without)
    assert status_e == Status.Optimal
    np.testing.assert_allclose(xe[[0, 1, 6, 7]], 0, atol=1e-6)
    np.testing.assert_allclose(xe[2] + xe[8], m_g, rtol=1e-9)

# The acceleration level from Python: a Layout places the acceleration tasks, the dynamics and the torque
# limits at their blocks; every solution satisfies the equations of motion (checked here with numpy on the
# model's M, h and Jacobians); the torques follow; COMAN stands under torque control in the simulator.
import os

import numpy as np
import pytest

import mot
from mot.constraints import TaskToConstraint
from mot.constraints.acceleration import TorqueLimits
from mot.constraints.force import FrictionCones
from mot.tasks import acceleration as acc
from mot.tasks.force import Regularization


def standing(model):
    q = model.neutral()
    for j in ("LHipSag", "RHipSag", "LAnkSag", "RAnkSag"):
        q[model.jointIndexQ(j)] = -0.25
    for j in ("LKneeSag", "RKneeSag"):
        q[model.jointIndexQ(j)] = 0.5
    return q


def id_problem(models_dir):
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    model.setJointPosition(standing(model))
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts = mot.force.Contacts(model, ["l_sole", "r_sole"])
    x = mot.stack.Layout.inverseDynamics(model, contacts)
    com = acc.CoM(model)
    stack = ((x(acc.Contact(model, "l_sole")) + x(acc.Contact(model, "r_sole"))) / x(com)
             / (x(acc.Postural(model)) + x(Regularization(contacts, 1e-4)))
             << x(TaskToConstraint(acc.DynamicFeasibility(model, contacts))) << x(TorqueLimits(model, contacts))
             << x(FrictionCones(contacts, 0.8)))
    return model, contacts, x, com, mot.stack.AutoStack(stack)


def test_layout_places_blocks_and_names_errors(models_dir):
    model, contacts, x, _, stack = id_problem(models_dir)
    nv = model.nv()
    assert x.blocks() == [("qddot", nv), ("wrench:l_sole", 6), ("wrench:r_sole", 6)]
    assert x.offset("wrench:r_sole") == nv + 6
    assert stack.n() == nv + 12
    assert acc.CoM(model).blocks() == [("qddot", nv)]
    with pytest.raises(ValueError, match="wrench:r_sole"):
        x.offset("wrench:r_sol")
    with pytest.raises(ValueError, match=r"is a velocity task \(x = v\)"):
        x(mot.tasks.velocity.Postural(model))
    # A velocity task beside an acceleration one: refused by name (it was accepted, x meaning two things).
    with pytest.raises(ValueError, match="a velocity task or constraint"):
        mot.stack.AutoStack(acc.Postural(model) / mot.tasks.velocity.CoM(model))
    with pytest.raises(ValueError, match="without its dynamics"):
        mot.stack.AutoStack(x(acc.CoM(model)) / x(Regularization(contacts)))


def test_solutions_satisfy_the_equations_of_motion(models_dir):
    model, contacts, x, com, stack = id_problem(models_dir)
    nv = model.nv()
    rng = np.random.default_rng(1)
    solver = None
    q0 = standing(model)
    inverse = mot.dynamics.InverseDynamics(model, contacts)
    for trial in range(5):
        q = q0.copy()
        q[7:] += 0.05 * rng.standard_normal(model.nq() - 7)
        v = 0.2 * rng.standard_normal(nv)
        model.setJointPosition(q)
        model.setJointVelocity(v)
        model.update()
        com.setReference(model.getCOM() + np.array([0.0, 0.0, -0.02]))
        stack.update()
        if solver is None:
            solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
        status, sol = solver.solve(stack)
        assert status == mot.solvers.Status.Optimal
        qdd, w = x.segment(sol, "qddot"), sol[nv:]
        f = model.getInertiaMatrix() @ qdd + model.getNonlinearTerms() + model.jointDamping() * v
        for i, link in enumerate(["l_sole", "r_sole"]):
            f -= model.getJacobian(link).T @ w[6 * i:6 * i + 6]
        scale = max(1.0, np.abs(model.getNonlinearTerms()).max())
        assert np.abs(f[:6]).max() < 1e-9 * scale
        assert np.all(np.abs(f[6:]) <= model.effortMax()[6:] * (1 + 1e-9))
        inverse.compute(qdd, w)
        np.testing.assert_allclose(inverse.torques(), f[6:], atol=1e-9 * scale)


def test_coman_stands_under_torque_control(models_dir):
    model, contacts, x, _, stack = id_problem(models_dir)
    options = mot.sim.Options()
    options.actuation = mot.sim.Actuation.Torque
    options.contact_links = ["l_sole", "r_sole"]
    options.foot_size = np.array([0.2, 0.1])
    sim = mot.sim.Simulator(os.path.join(models_dir, "coman", "coman_floating_base.urdf"), options, model)
    q0 = model.getJointPosition()
    sim.reset(q0)
    inverse = mot.dynamics.InverseDynamics(model, contacts)
    stack.update()
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    nv = model.nv()
    for _ in range(500):
        model.setJointPosition(sim.q())
        model.setJointVelocity(sim.v())
        model.update()
        stack.update()
        status, sol = solver.solve(stack)
        assert status == mot.solvers.Status.Optimal
        inverse.compute(sol[:nv], sol[nv:])
        sim.setTorque(inverse.generalizedForces())
        sim.step()
    assert np.linalg.norm(sim.q()[:2] - q0[:2]) < 0.01
    assert abs(sim.q()[2] - q0[2]) < 0.01
    with pytest.raises(RuntimeError, match="setReference"):
        sim.setReference(q0, np.zeros(nv))


def test_acceleration_limits_bound_qddot(panda):
    from mot.constraints.acceleration import JointLimits, VelocityLimits
    dt = 1e-3
    q = 0.5 * (panda.qMin() + panda.qMax())
    j = panda.jointIndexQ("panda_joint4")
    q[j] = panda.qMax()[j] - 1e-3  # 1 mrad from the limit, moving toward it
    v = np.zeros(panda.nv())
    v[j] = 0.5
    panda.setJointPosition(q)
    panda.setJointVelocity(v)
    panda.update()
    limits, speeds = JointLimits(panda, dt, 10.0), VelocityLimits(panda, dt)
    limits.update()
    speeds.update()
    assert limits.blocks() == [("qddot", panda.nv())]
    assert limits.upperBound()[j] == pytest.approx(-10.0)  # too fast to stop: brake at a_max
    assert speeds.upperBound()[j] == pytest.approx((panda.vMax()[j] - 0.5) / dt)
    with pytest.raises(ValueError, match="dt"):
        JointLimits(panda, 0.0, 10.0)


def test_acceleration_cartesian_relative_to_a_base_link(models_dir):
    """acceleration.Cartesian(model, link, base_link, name=name): base-frame pose, and the floating base moves nothing."""
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    model.setJointPosition(standing(model))
    model.update()
    hand = acc.Cartesian(model, "LSoftHand", "DWYTorso", name="hand")
    assert hand.baseLink() == model.linkId("DWYTorso")
    hand.update()
    expected = np.linalg.inv(model.getPose("DWYTorso")) @ model.getPose("LSoftHand")
    np.testing.assert_allclose(hand.pose(), expected, atol=1e-12)
    v = np.zeros(model.nv())
    v[:6] = [0.3, -0.2, 0.1, 0.4, 0.5, -0.6]
    np.testing.assert_allclose(hand.A() @ v, np.zeros(6), atol=1e-12)
    with pytest.raises(ValueError, match="DWYTorso"):
        acc.Cartesian(model, "LSoftHand", "DWYTorsoo", name="bad")


def test_acceleration_cartesian_takes_the_velocity_options(models_dir):
    """offset and body frame, as velocity.Cartesian's (mot/tasks/frame_feature.h): the same rows."""
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    model.setJointPosition(standing(model))
    model.update()
    a = acc.Cartesian(model, "LSoftHand", "DWYTorso", name="tool")
    v = mot.tasks.velocity.Cartesian(model, "LSoftHand", "DWYTorso", name="tool")
    for t in (a, v):
        t.setOffset([0.0, 0.0, 0.1])
        t.resetReference()
        t.setBodyFrame(True)
        t.update()
    assert a.isBodyFrame() and a.offset()[2] == 0.1 and a.link() == v.link()
    np.testing.assert_allclose(a.A(), v.A(), atol=1e-14)
    np.testing.assert_allclose(a.pose(), v.pose(), atol=1e-14)
    np.testing.assert_allclose(a.error(), np.zeros(6), atol=1e-12)


def torque_squat_in_python(model):
    """examples/torque_squat.yaml, written with the Python API."""
    contacts = mot.force.Contacts(model, ["l_sole", "r_sole"])
    x = mot.stack.Layout.inverseDynamics(model, contacts)
    com = acc.CoM(model)
    com.setGains(100.0)
    legs = {side + j for side in "LR" for j in ("HipSag", "HipLat", "HipYaw", "KneeSag", "AnkSag", "AnkLat")}
    com.setActiveJointsMask([i < 6 or model.jointNameOfV(i) in legs for i in range(model.nv())])
    upright = acc.Cartesian(model, "Waist", name="Upright")
    upright.setGains(100.0)
    joint_limits = mot.constraints.acceleration.JointLimits(model, 0.001, 20.0)
    margin = np.r_[np.zeros(7), np.full(model.nq() - 7, 0.005)]
    joint_limits.setLimits(model.qMin() + margin, model.qMax() - margin)
    posture = acc.Postural(model)
    posture.setGains(100.0)
    q_bent = model.getJointPosition().copy()
    for joint, value in (("LKneeSag", 1.0), ("RKneeSag", 1.0), ("LHipSag", -0.5), ("RHipSag", -0.5),
                         ("LAnkSag", -0.5), ("RAnkSag", -0.5)):
        q_bent[model.jointIndexQ(joint)] = value
    posture.setReference(q_bent)
    forces = Regularization(contacts, 1e-3, "Forces")
    forces.setWeight(1e-4)
    cop = mot.constraints.force.CoP(contacts, mot.constraints.force.Rectangle(-0.1, 0.1, -0.05, 0.05))
    stack = ((x(acc.Contact(model, "l_sole")) + x(acc.Contact(model, "r_sole")) + x(upright % [3, 4, 5])) / x(com)
             / (x(posture) + x(forces))
             << x(TaskToConstraint(acc.DynamicFeasibility(model, contacts)))
             << x(joint_limits) << x(TorqueLimits(model, contacts))
             << x(cop) << x(FrictionCones(contacts, 0.8)))
    return contacts, mot.stack.AutoStack(stack)


def test_yaml_cpp_and_python_build_the_same_inverse_dynamics(models_dir):
    """examples/torque_squat.yaml loaded (mot.io.loadProblem) and the same problem written in Python: x equal to
    1e-12 at random states."""
    path = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "torque_squat.yaml")
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    rng = np.random.default_rng(4)
    q0 = standing(model)
    model.setJointPosition(q0)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts, stack = torque_squat_in_python(model)  # references taken at q0, as the file's
    problem = mot.io.loadProblem(path)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    optimal = 0
    for trial in range(6):
        q = q0.copy()
        q[7:] = np.clip(q[7:] + 0.1 * rng.normal(size=model.nq() - 7), model.qMin()[7:], model.qMax()[7:])
        v = np.zeros(model.nv())
        v[6:] = 0.5 * rng.normal(size=model.nv() - 6)
        model.setJointPosition(q)
        model.setJointVelocity(v)
        model.update()
        stack.update()
        status, x = solver.solve(stack)
        problem.model().setJointPosition(q)
        problem.model().setJointVelocity(v)
        problem.setTime(0.0)
        problem.update()
        problem.resetSolver()  # a cold solve, as the Python solver's first
        status_file, x_file = problem.solve()
        assert status == status_file
        if status != mot.solvers.Status.Optimal:
            continue
        optimal += 1
        assert np.max(np.abs(x - x_file)) <= 1e-12 * max(1.0, np.max(np.abs(x)))
    assert optimal >= 5


def test_acceleration_gaze(models_dir):
    """acceleration.Gaze: the velocity Gaze's direction and rows, a PD law on the sphere (at rest b = kp e)."""
    model = mot.model.loadModel(os.path.join(models_dir, "coman", "coman_floating_base.urdf"))
    model.setJointPosition(standing(model))
    model.update()
    a = acc.Gaze(model, "DWYTorso", [1.0, 0.0, 0.0], name="look")
    v = mot.tasks.velocity.Gaze(model, "DWYTorso", [1.0, 0.0, 0.0], name="look")
    target = model.getPose("DWYTorso")[:3, 3] + np.array([1.0, 0.5, 0.2])
    for t in (a, v):
        t.setTarget(target)
        t.update()
    np.testing.assert_allclose(a.A(), v.A(), atol=1e-12)
    np.testing.assert_allclose(a.error(), v.error(), atol=1e-14)
    np.testing.assert_allclose(a.b(), a.kp() * a.error(), atol=1e-12)
    with pytest.raises(ValueError, match="axis"):
        acc.Gaze(model, "DWYTorso", [0.0, 0.0, 0.0], name="bad")

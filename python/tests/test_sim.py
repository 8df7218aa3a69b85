# The documented user loop in Python, in MuJoCo's physics: COMAN's robot squat stack (acceleration limits
# within viability and velocity limits, the safe fallback through AutoStack.afterSolve) drives the
# position servos of mot.sim.Simulator. Measured: no fall, feet still, joints smooth and inside their limits.
import os

import numpy as np
import pytest

import mot
from conftest import bent_posture
from mot.constraints.velocity import AccelerationLimits, JointLimits, VelocityLimits
from mot.tasks.velocity import Cartesian, CoM, MinimumAcceleration, Postural

A_MAX, DT = 20.0, 0.001


def robot_stack(model):
    lfoot, rfoot = Cartesian(model, "l_sole", name="LFoot"), Cartesian(model, "r_sole", name="RFoot")
    upright = Cartesian(model, "Waist", name="Upright") % [3, 4, 5]
    com = CoM(model)
    arms = [j for j in model.jointNames() if j[1:3] in ("Sh", "El", "Fo", "Wr")]
    mask = [True] * model.nv()
    for j in arms + ["WaistLat", "WaistSag", "WaistYaw"]:
        mask[model.jointIndexV(j)] = False
    com.setActiveJointsMask(mask)
    lwrist = Cartesian(model, "l_wrist", "Waist", name="LWrist")
    rwrist = Cartesian(model, "r_wrist", "Waist", name="RWrist")
    posture, smooth = Postural(model), MinimumAcceleration(model)
    smooth.setWeight(1e-2)
    for t in (lfoot, rfoot, com, lwrist, rwrist):
        t.setLambda(50.0)
    posture.setLambda(5.0)
    limits = JointLimits(model, DT)
    limits.setAccelerationLimits(A_MAX)
    limits.setBoundCommand(True)
    vlimits = VelocityLimits(model)
    alimits = AccelerationLimits(model, DT, A_MAX, [limits, vlimits])
    stack = mot.stack.AutoStack(((lfoot + rfoot + upright) / com / (lwrist + rwrist) / (posture + smooth))
                                << limits << vlimits << alimits)
    return stack, com


def test_python_loop_in_the_simulator(models_dir):
    urdf = os.path.join(models_dir, "coman", "coman_floating_base.urdf")
    model = mot.model.loadModel(urdf)
    q0 = bent_posture(model)
    model.setJointPosition(q0)
    model.update()
    stack, com = robot_stack(model)
    solver = mot.solvers.Ihqp(stack)
    options = mot.sim.Options()
    options.dt = DT
    options.contact_links = ["l_sole", "r_sole"]
    sim = mot.sim.Simulator(urdf, options, model)
    sim.reset(q0)
    c0 = com.reference().copy()
    feet0 = [sim.contactPose(i)[:2, 3].copy() for i in range(2)]
    q_ref, v_prev = q0.copy(), np.zeros(model.nv())
    height0 = sim.q()[2]
    for k in range(1500):
        com.setReference(c0 - np.array([0.0, 0.0, 0.05 * min(k * DT, 1.0)]), np.array([0.0, 0.0, -0.05 if k * DT < 1 else 0.0]))
        model.setJointPosition(sim.q())          # sense
        model.update()
        stack.update()
        status, v = solver.solve(stack)
        v, fallback = stack.afterSolve(status, v)  # the safe pattern: a failed cycle brakes
        sim.setReference(q_ref, v)                 # act: the servos track the integrated command
        sim.step()
        q_ref = model.integrate(q_ref, v, DT)
        assert np.all(np.abs(v[6:] - v_prev[6:]) <= A_MAX * DT + 1e-9)
        v_prev = v
    q = sim.q()
    assert q[2] > 0.8 * height0 - 0.05               # standing
    for i in range(2):
        assert sim.inContact(i)
        assert np.linalg.norm(sim.contactPose(i)[:2, 3] - feet0[i]) < 1e-3
    assert np.all(q[7:] <= model.qMax()[7:] + 1e-9) and np.all(q[7:] >= model.qMin()[7:] - 1e-9)
    assert abs(sim.contactWrench(0)[2] + sim.contactWrench(1)[2] - model.getMass() * 9.81) < 0.1 * model.getMass() * 9.81


def test_simulator_errors_are_named(models_dir):
    urdf = os.path.join(models_dir, "coman", "coman_floating_base.urdf")
    model = mot.model.loadModel(urdf)
    options = mot.sim.Options()
    options.contact_links = ["l_wrist"]
    with pytest.raises(ValueError, match="no collision geometry"):
        mot.sim.Simulator(urdf, options, model)
    options.contact_links = []
    options.max_velocity = 1e-3
    sim = mot.sim.Simulator(urdf, options, model)
    sim.reset(bent_posture(model))
    with pytest.raises(mot.sim.SimulationError, match="diverged at t = "):
        for _ in range(100):
            sim.step()
    options.world.boxes = [mot.sim.Box("rock", [1.0, 1.0, -1.0])]
    with pytest.raises(ValueError, match="world box 'rock'"):
        mot.sim.Simulator(urdf, options, model)

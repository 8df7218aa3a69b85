"""Unitree G1 (MuJoCo Menagerie's MJCF as shipped) squats in MuJoCo's physics, from Python: the stack of
examples/g1_squat.yaml built with the mot module and run in the documented user loop (sense, update, solve,
afterSolve, act). Run:  PYTHONPATH=build/release/python python3 examples/g1_squat.py [seconds]
"""
import os
import sys

import numpy as np

import mot
from mot.constraints.velocity import AccelerationLimits, JointLimits, VelocityLimits
from mot.tasks.velocity import Cartesian, Com, MinimumAcceleration, Postural

A_MAX, DT = 20.0, 0.001
MODELS = os.environ.get("MOT_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "shared", "models"))
G1 = os.path.join(MODELS, "menagerie", "unitree_g1", "scene.xml")


def bent(model):
    """Knees bent (straight knees make the CoM's height singular), the fingers inside their ranges."""
    q = model.neutral()
    for joint, value in {"left_hip_pitch_joint": -0.3, "right_hip_pitch_joint": -0.3, "left_knee_joint": 0.6,
                         "right_knee_joint": 0.6, "left_ankle_pitch_joint": -0.3, "right_ankle_pitch_joint": -0.3,
                         "left_elbow_pitch_joint": 0.5, "right_elbow_pitch_joint": 0.5, "left_two_joint": 0.1,
                         "left_four_joint": -0.1, "left_six_joint": -0.1, "right_two_joint": -0.1,
                         "right_four_joint": 0.1, "right_six_joint": 0.1}.items():
        q[model.jointIndexQ(joint)] = value
    return q


def squat_stack(model):
    lfoot, rfoot = Cartesian("LFoot", model, "left_foot"), Cartesian("RFoot", model, "right_foot")
    upright = Cartesian("Upright", model, "pelvis") % [3, 4, 5]
    com = Com(model)
    mask = [True] * model.nv()
    for j in model.jointNames():  # the CoM level moves the legs only
        if j == "torso_joint" or "shoulder" in j or "elbow" in j:
            mask[model.jointIndexV(j)] = False
    com.setActiveJointsMask(mask)
    posture, smooth = Postural(model), MinimumAcceleration(model)
    smooth.setWeight(1e-2)
    for t in (lfoot, rfoot, upright, com):
        t.setLambda(50.0)
    posture.setLambda(5.0)
    limits = JointLimits(model, DT)
    limits.setAccelerationLimits(A_MAX)
    limits.setBoundCommand(True)
    limits.setLimits(model.qMin() + 0.02, model.qMax() - 0.02)  # 0.02 rad inside the file's ranges
    vlimits = VelocityLimits(model)
    alimits = AccelerationLimits(model, DT, A_MAX, [limits, vlimits])
    stack = mot.stack.AutoStack(((lfoot + rfoot + upright) / com / (posture + smooth)) << limits << vlimits << alimits)
    return stack, com


def run(seconds=5.0, depth=0.2):
    """Stands 0.5 s, then the CoM reference goes `depth` m down over 3.5 s. Returns the measured run."""
    model = mot.model.loadModel(G1)
    q0 = bent(model)
    model.setJointPosition(q0)
    model.update()
    stack, com = squat_stack(model)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-3))
    options = mot.sim.Options()
    options.dt = DT
    options.contact_links = ["left_foot", "right_foot"]
    options.kp, options.kd = np.full(model.nv(), 3000.0), np.full(model.nv(), 150.0)
    sim = mot.sim.Simulator(G1, options, model)
    sim.reset(q0)
    c0 = com.reference().copy()
    q_ref, v_prev, max_dv, failed = q0.copy(), np.zeros(model.nv()), 0.0, 0
    for k in range(int(round(seconds / DT))):
        s = min(max((k * DT - 0.5) / 3.5, 0.0), 1.0)  # minimum jerk
        com.setReference(c0 - np.array([0, 0, depth * (10 * s**3 - 15 * s**4 + 6 * s**5)]),
                         np.array([0, 0, -depth * (30 * s**2 - 60 * s**3 + 30 * s**4) / 3.5 if 0 < s < 1 else 0.0]))
        model.setJointPosition(sim.q())            # sense
        model.update()
        stack.update()
        status, v = solver.solve(stack)
        failed += status != mot.solvers.Status.Optimal
        v, _ = stack.afterSolve(status, v)         # a failed cycle brakes
        sim.setReference(q_ref, v)                 # act: the servos track the integrated command
        sim.step()
        q_ref = model.integrate(q_ref, v, DT)
        max_dv = max(max_dv, np.abs(v[6:] - v_prev[6:]).max())
        v_prev = v
    return {"model": model, "sim": sim, "com_drop": c0[2] - model.getCOM()[2], "max_dv": max_dv, "failed": failed}


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    sim = r["sim"]
    print(f"G1 squat from Python: CoM {r['com_drop']:.3f} m down, max |dv| {r['max_dv']:.4f} rad/s per cycle, "
          f"{r['failed']} failed cycles, feet in contact {[sim.inContact(i) for i in range(2)]}")

"""Unitree G1 (MuJoCo Menagerie's MJCF as shipped) squats in MuJoCo's physics, from Python: the stack of
examples/g1_squat.yaml built with the mot module and run in the documented user loop (sense, update, solve,
afterSolve, act).   Run:  PYTHONPATH=build/release/python python3 examples/g1_squat.py [seconds]
"""
import sys

import numpy as np

import mot
import sim_loops
from sim_loops import minimum_jerk, model_path, servos, velocity_loop

A_MAX, DT = 20.0, 0.001
G1 = model_path("menagerie", "unitree_g1", "scene.xml")
UPPER_BODY = ["torso_joint"] + [f"{s}_{j}_joint" for s in ("left", "right") for j in
                                ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow_pitch", "elbow_roll")]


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


def velocity_stack(model, hand=None):
    """(feet + upright pelvis) / CoM on the legs / [hand] / (posture + smooth) << viable limits."""
    return sim_loops.velocity_stack(model, ["left_foot", "right_foot"], "pelvis", UPPER_BODY, hand, A_MAX, DT)


def simulate(model, stack, q0, seconds, each=None):
    sim = servos(G1, model, ["left_foot", "right_foot"], 3000.0, 150.0, dt=DT)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-3))
    return sim, velocity_loop(model, sim, stack, solver, q0, seconds, DT, each)


def run(seconds=5.0, depth=0.2):
    """Stands 0.5 s, then the CoM reference goes `depth` m down over 3.5 s. Returns the measured run."""
    model = mot.model.loadModel(G1)
    q0 = bent(model)
    model.setJointPosition(q0)
    model.update()
    stack, com = velocity_stack(model)
    c0 = com.reference().copy()

    def lower(k):
        s, ds = minimum_jerk(k * DT, 0.5, 3.5)
        com.setReference(c0 - np.array([0, 0, depth * s]), np.array([0, 0, -depth * ds]))

    sim, r = simulate(model, stack, q0, seconds, lower)
    return dict(r, model=model, sim=sim, com_drop=c0[2] - model.getCOM()[2])


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    sim = r["sim"]
    print(f"G1 squat from Python: CoM {r['com_drop']:.3f} m down, max |dv| {r['max_dv']:.4f} rad/s per cycle, "
          f"{r['failed']} failed cycles, feet in contact {[sim.inContact(i) for i in range(2)]}")

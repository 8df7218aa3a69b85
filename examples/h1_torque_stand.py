"""Unitree H1 (MuJoCo Menagerie's MJCF as shipped, 5-joint legs) stands under the torque stack, from Python: the
stack of examples/h1_torque_stand.yaml (its header says why the feet's roll is free), its inverse dynamics on
MuJoCo's motors.   Run:  PYTHONPATH=build/release/python python3 examples/h1_torque_stand.py [seconds]
"""
import sys

import numpy as np

import mot
from sim_loops import model_path, motors, torque_loop, torque_stack

H1 = model_path("menagerie", "unitree_h1", "scene.xml")
FEET = ["left_ankle_link", "right_ankle_link"]
ARMS = ["torso"] + [f"{s}_{j}" for s in ("left", "right") for j in ("shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow")]


def run(seconds=5.0):
    model = mot.model.loadModel(H1)
    q0 = model.neutral()
    for joint, value in {"left_hip_pitch": -0.2, "right_hip_pitch": -0.2, "left_knee": 0.4, "right_knee": 0.4,
                         "left_ankle": -0.2, "right_ankle": -0.2}.items():
        q0[model.jointIndexQ(joint)] = value
    model.setJointPosition(q0)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts = mot.force.Contacts(model, FEET)
    stack, com = torque_stack(model, contacts, FEET, "pelvis", ARMS, cop=(-0.02, 0.12, -0.008, 0.008),
                              contact_rows=[0, 1, 2, 4, 5])
    sim = motors(H1, model, FEET)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    c0, error = com.reference().copy(), [0.0]

    def track(k):
        error[0] = max(error[0], np.linalg.norm(model.getCOM() - c0))

    r = torque_loop(model, contacts, sim, stack, solver, q0, seconds, each=track)
    return dict(r, model=model, sim=sim, com_error=error[0], q0=q0)


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    sim = r["sim"]
    print(f"H1 stand from Python: {r['failed']} failed cycles, CoM within {r['com_error'] * 1e3:.2f} mm, "
          f"feet in contact {[sim.inContact(i) for i in range(2)]}")

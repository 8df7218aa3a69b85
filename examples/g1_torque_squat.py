"""Unitree G1 under the torque stack, from Python: the stack of examples/g1_torque_squat.yaml, its inverse
dynamics on MuJoCo's motors; it stands 0.5 s, then squats 0.1 m.
Run:  PYTHONPATH=build/release/python python3 examples/g1_torque_squat.py [seconds]
"""
import sys

import numpy as np

import mot
from g1_squat import DT, G1, UPPER_BODY, bent
from sim_loops import minimum_jerk, motors, torque_loop, torque_stack

FEET = ["left_foot", "right_foot"]


def run(seconds=5.0, depth=0.1):
    model = mot.model.loadModel(G1)
    q0 = bent(model)
    model.setJointPosition(q0)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts = mot.force.Contacts(model, FEET)
    stack, com = torque_stack(model, contacts, FEET, "pelvis", UPPER_BODY, cop=(-0.05, 0.12, -0.015, 0.015))
    sim = motors(G1, model, FEET)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    c0, error = com.reference().copy(), [0.0]

    def lower(k):
        s, ds = minimum_jerk(k * DT, 0.5, 4.0)
        com.setReference(c0 - np.array([0, 0, depth * s]), np.array([0, 0, -depth * ds]), np.zeros(3))
        error[0] = max(error[0], np.linalg.norm(model.getCOM() - com.reference()))

    r = torque_loop(model, contacts, sim, stack, solver, q0, seconds, DT, lower)
    return dict(r, model=model, sim=sim, com_error=error[0], com_drop=c0[2] - model.getCOM()[2])


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    print(f"G1 torque squat from Python: CoM {r['com_drop']:.3f} m down, within {r['com_error'] * 1e3:.2f} mm of its "
          f"reference, {r['failed']} failed cycles")

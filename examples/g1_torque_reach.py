"""Unitree G1 reaches 0.2 m forward and 0.1 m up with its left palm, standing, under the torque stack, from
Python: the stack of examples/g1_torque_reach.yaml, its inverse dynamics on MuJoCo's motors.
Run:  PYTHONPATH=build/release/python python3 examples/g1_torque_reach.py [seconds]
"""
import sys

import numpy as np

import mot
from g1_squat import DT, G1, UPPER_BODY, bent
from mot.tasks import acceleration as acc
from sim_loops import minimum_jerk, motors, torque_loop, torque_stack

FEET = ["left_foot", "right_foot"]


def run(seconds=5.0, offset=(0.2, 0.0, 0.1)):
    model = mot.model.loadModel(G1)
    q0 = bent(model)
    model.setJointPosition(q0)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts = mot.force.Contacts(model, FEET)
    palm = acc.Cartesian(model, "left_palm", "pelvis", name="LPalm")
    palm.setGains(400.0)  # stiff: the arm joints' friction (0.1 N m) is not compensated
    stack, _ = torque_stack(model, contacts, FEET, "pelvis", UPPER_BODY, cop=(-0.05, 0.12, -0.015, 0.015),
                            hand=palm % [0, 1, 2])
    sim = motors(G1, model, FEET)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    start, worst = palm.reference().copy(), [0.0]

    def reach(k):
        s, ds = minimum_jerk(k * DT, 0.5, 2.5)
        T = start.copy()
        T[:3, 3] += s * np.array(offset)
        palm.setReference(T, np.concatenate([ds * np.array(offset), np.zeros(3)]), np.zeros(6))
        worst[0] = max(worst[0], np.linalg.norm(palm.pose()[:3, 3] - T[:3, 3]))

    r = torque_loop(model, contacts, sim, stack, solver, q0, seconds, DT, reach)
    final = np.linalg.norm(palm.pose()[:3, 3] - (start[:3, 3] + np.array(offset)))
    return dict(r, model=model, sim=sim, palm_error=final, palm_worst=worst[0])


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    print(f"G1 torque reach from Python: palm {r['palm_error'] * 1e3:.3f} mm from its target at the end "
          f"(worst {r['palm_worst'] * 1e3:.2f} mm), {r['failed']} failed cycles")

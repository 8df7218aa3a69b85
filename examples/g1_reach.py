"""Unitree G1 reaches 0.2 m forward and 0.1 m up with its left palm, standing, from Python: the stack of
examples/g1_reach.yaml (examples/g1_squat.py's, the palm's position a level between the CoM and the posture).
Run:  PYTHONPATH=build/release/python python3 examples/g1_reach.py [seconds]
"""
import sys

import numpy as np

import mot
from g1_squat import DT, G1, bent, simulate, velocity_stack
from mot.tasks.velocity import Cartesian
from sim_loops import minimum_jerk


def run(seconds=5.0, offset=(0.2, 0.0, 0.1)):
    model = mot.model.loadModel(G1)
    q0 = bent(model)
    model.setJointPosition(q0)
    model.update()
    palm = Cartesian(model, "left_palm", "pelvis", name="LPalm")
    palm.setLambda(10.0)  # on the task itself: its row selection shares it
    hand = palm % [0, 1, 2]
    stack, _ = velocity_stack(model, hand)
    start = palm.reference().copy()
    worst = [0.0]

    def reach(k):
        s, ds = minimum_jerk(k * DT, 0.5, 2.5)
        T = start.copy()
        T[:3, 3] += s * np.array(offset)
        palm.setReference(T, np.concatenate([ds * np.array(offset), np.zeros(3)]))
        worst[0] = max(worst[0], np.linalg.norm(palm.pose()[:3, 3] - palm.reference()[:3, 3]))

    sim, r = simulate(model, stack, q0, seconds, reach)
    final = np.linalg.norm(palm.pose()[:3, 3] - (start[:3, 3] + np.array(offset)))
    return dict(r, model=model, sim=sim, palm_error=final, palm_worst=worst[0])


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    print(f"G1 reach from Python: palm {r['palm_error'] * 1e3:.3f} mm from its target at the end "
          f"(worst {r['palm_worst'] * 1e3:.2f} mm), {r['failed']} failed cycles")

"""Unitree Go1 (example-robot-data's URDF and SRDF as shipped) stands on its four point feet under the torque
stack and lowers its trunk 5 cm, from Python: the stack of examples/go1_torque_stand.yaml (point contacts, the
cones about the ground's normal), its inverse dynamics on MuJoCo's motors.
Run:  PYTHONPATH=build/release/python python3 examples/go1_torque_stand.py [seconds]
"""
import sys

import numpy as np

import mot
from sim_loops import minimum_jerk, model_path, motors, torque_loop, torque_stack

DT = 0.001
GO1 = model_path("example-robot-data", "robots", "go1_description", "urdf", "go1.urdf")
SRDF = model_path("example-robot-data", "robots", "go1_description", "srdf", "go1.srdf")
FEET = ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]


def run(seconds=4.0, depth=0.05):
    load = mot.model.LoadOptions()
    load.floating_base, load.srdf_path = True, SRDF
    model = mot.model.loadModel(GO1, load)
    q0 = model.neutral()
    for leg in ("FL", "FR", "RL", "RR"):  # the SRDF's standing
        q0[model.jointIndexQ(leg + "_thigh_joint")] = 0.8
        q0[model.jointIndexQ(leg + "_calf_joint")] = -1.853
    model.setJointPosition(q0)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts = mot.force.Contacts(model, FEET, mot.force.ContactType.Point)
    # The foot frames turn with the calves: the cones are about the ground's normal.
    stack, com = torque_stack(model, contacts, FEET, "trunk", cone_normal=[0, 0, 1])
    sim = motors(GO1, model, FEET, load)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    c0, error = com.reference().copy(), [0.0]

    def lower(k):
        s, ds = minimum_jerk(k * DT, 1.0, 1.5)
        com.setReference(c0 - np.array([0, 0, depth * s]), np.array([0, 0, -depth * ds]), np.zeros(3))
        error[0] = max(error[0], np.linalg.norm(model.getCOM() - com.reference()))

    r = torque_loop(model, contacts, sim, stack, solver, q0, seconds, DT, lower)
    return dict(r, model=model, sim=sim, com_error=error[0], com_drop=c0[2] - model.getCOM()[2])


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 4.0)
    sim = r["sim"]
    print(f"Go1 stand from Python: trunk {r['com_drop'] * 1e3:.1f} mm lower, CoM within {r['com_error'] * 1e3:.2f} mm, "
          f"{r['failed']} failed cycles, feet in contact {[sim.inContact(i) for i in range(4)]}")

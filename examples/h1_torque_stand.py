"""Unitree H1 (MuJoCo Menagerie's MJCF as shipped, 5-joint legs) stands under the torque stack, from Python: the
stack of examples/h1_torque_stand.yaml built with the mot module, its inverse dynamics on MuJoCo's motors.
Run:  PYTHONPATH=build/release/python python3 examples/h1_torque_stand.py [seconds]
"""
import os
import sys

import numpy as np

import mot
from mot.constraints import TaskToConstraint
from mot.constraints.acceleration import JointLimits, TorqueLimits
from mot.constraints.force import CoP, FrictionCones, Rectangle
from mot.tasks import acceleration as acc
from mot.tasks.force import Regularization

DT = 0.001
MODELS = os.environ.get("MOT_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "shared", "models"))
H1 = os.path.join(MODELS, "menagerie", "unitree_h1", "scene.xml")
FEET = ["left_ankle_link", "right_ankle_link"]


def stand_stack(model):
    contacts = mot.force.Contacts(model, FEET)
    x = mot.stack.Layout.inverseDynamics(model, contacts)
    # A 5-joint leg cannot roll its foot: its contact leaves the roll (row 3) to the ground.
    feet = [acc.Contact(model, link) % [0, 1, 2, 4, 5] for link in FEET]
    pelvis = acc.Cartesian("Upright", model, "pelvis")
    com, posture = acc.CoM(model), acc.Postural(model)
    mask = [True] * model.nv()
    for j in model.jointNames():
        if j == "torso" or "shoulder" in j or "elbow" in j:
            mask[model.jointIndexV(j)] = False
    com.setActiveJointsMask(mask)
    for t in (pelvis, com, posture):
        t.setGains(100.0)
    upright = pelvis % [3, 4, 5]  # its orientation only
    limits = JointLimits(model, DT, 20.0)
    limits.setLimits(model.qMin() + 0.005, model.qMax() - 0.005)
    stack = ((x(feet[0]) + x(feet[1]) + x(upright)) / x(com) / (x(posture) + x(Regularization(contacts, 1e-4)))
             << x(TaskToConstraint(acc.DynamicFeasibility(model, contacts))) << x(limits)
             << x(TorqueLimits(model, contacts)) << x(CoP(contacts, Rectangle(-0.02, 0.12, -0.008, 0.008)))
             << x(FrictionCones(contacts, 0.8)))
    return contacts, mot.stack.AutoStack(stack), com


def run(seconds=5.0):
    model = mot.model.loadModel(H1)
    q0 = model.neutral()
    for joint, value in {"left_hip_pitch": -0.2, "right_hip_pitch": -0.2, "left_knee": 0.4, "right_knee": 0.4,
                         "left_ankle": -0.2, "right_ankle": -0.2}.items():
        q0[model.jointIndexQ(joint)] = value
    model.setJointPosition(q0)
    model.setJointVelocity(np.zeros(model.nv()))
    model.update()
    contacts, stack, com = stand_stack(model)
    options = mot.sim.Options()
    options.dt = DT
    options.actuation = mot.sim.Actuation.Torque
    options.contact_links = FEET
    sim = mot.sim.Simulator(H1, options, model)
    sim.reset(q0)
    inverse = mot.dynamics.InverseDynamics(model, contacts)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-12))
    nv, c0, failed, com_error = model.nv(), com.reference().copy(), 0, 0.0
    for _ in range(int(round(seconds / DT))):
        model.setJointPosition(sim.q())            # sense
        model.setJointVelocity(sim.v())
        model.update()
        stack.update()
        status, sol = solver.solve(stack)
        failed += status != mot.solvers.Status.Optimal
        inverse.compute(sol[:nv], sol[nv:])        # τ = S (M q̈ + h + D v − Σ Jᵀ w)
        sim.setTorque(inverse.generalizedForces())  # act
        sim.step()
        com_error = max(com_error, np.linalg.norm(model.getCOM() - c0))
    return {"model": model, "sim": sim, "failed": failed, "com_error": com_error, "q0": q0}


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    sim = r["sim"]
    print(f"H1 stand from Python: {r['failed']} failed cycles, CoM within {r['com_error'] * 1e3:.2f} mm, "
          f"feet in contact {[sim.inContact(i) for i in range(2)]}")

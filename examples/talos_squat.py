"""PAL Talos (example-robot-data's URDF and SRDF as shipped) squats 0.15 m from its SRDF's half-sitting pose on
its mesh feet, from Python: the stack of examples/talos_squat.yaml in the velocity loop, in MuJoCo's physics.
Run:  PYTHONPATH=build/release/python python3 examples/talos_squat.py [seconds]
"""
import sys

import numpy as np

import mot
from sim_loops import minimum_jerk, model_path, servos, velocity_loop, velocity_stack

DT = 0.001
TALOS = model_path("example-robot-data", "robots", "talos_data", "robots", "talos_reduced.urdf")
SRDF = model_path("example-robot-data", "robots", "talos_data", "srdf", "talos.srdf")
FEET = ["left_sole_link", "right_sole_link"]


def run(seconds=5.0, depth=0.15):
    load = mot.model.LoadOptions()
    load.floating_base, load.srdf_path = True, SRDF
    model = mot.model.loadModel(TALOS, load)
    q0 = model.neutral()
    half_sitting = next(g for g in model.srdf().group_states if g.name == "half_sitting")
    for joint, values in half_sitting.joint_values:  # the SRDF's pose of the legs and arms (not its root)
        if joint in model.jointNames() and len(values) == 1:
            q0[model.jointIndexQ(joint)] = values[0]
    model.setJointPosition(q0)
    model.update()
    upper = [j for j in model.jointNames() if j.startswith(("torso", "head", "arm", "gripper"))]
    stack, com = velocity_stack(model, FEET, "base_link", upper, dt=DT)
    sim = servos(TALOS, model, FEET, 20000.0, 400.0, load, dt=DT)  # stiff: 90 kg on the knees
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-3))
    c0 = com.reference().copy()

    def lower(k):
        s, ds = minimum_jerk(k * DT, 0.5, 3.5)
        com.setReference(c0 - np.array([0, 0, depth * s]), np.array([0, 0, -depth * ds]))

    r = velocity_loop(model, sim, stack, solver, q0, seconds, DT, lower)
    return dict(r, model=model, sim=sim, com_drop=c0[2] - model.getCOM()[2])


if __name__ == "__main__":
    r = run(float(sys.argv[1]) if len(sys.argv) > 1 else 5.0)
    sim = r["sim"]
    print(f"Talos squat from Python: CoM {r['com_drop']:.3f} m down, max |dv| {r['max_dv']:.4f} rad/s per cycle, "
          f"{r['failed']} failed cycles, feet in contact {[sim.inContact(i) for i in range(2)]}")

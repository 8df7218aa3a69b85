"""KUKA iiwa 14 (MuJoCo Menagerie's MJCF as shipped) moves its flange 0.5 m sideways past a box in its straight
path, from Python: the stack of examples/iiwa14_reach_around_box.yaml, CollisionAvoidance keeping its
collision spheres d_s = 3 cm from the box, in MuJoCo's physics.
Run:  PYTHONPATH=build/release/python python3 examples/iiwa14_reach_around_box.py [seconds]
"""
import sys

import numpy as np

import mot
from mot.constraints.velocity import AccelerationLimits, CollisionAvoidance, JointLimits, VelocityLimits
from mot.tasks.velocity import Cartesian, MinimumAcceleration, Postural
from sim_loops import minimum_jerk, model_path, servos, velocity_loop

A_MAX, DT = 20.0, 0.001
IIWA = model_path("menagerie", "kuka_iiwa_14", "scene.xml")


def run(seconds=5.0, offset=(0.0, 0.5, 0.0), avoid=True):
    model = mot.model.loadModel(IIWA)
    q0 = model.neutral()
    q0[model.jointIndexQ("joint2")], q0[model.jointIndexQ("joint4")], q0[model.jointIndexQ("joint6")] = 0.6, -1.2, 0.8
    model.setJointPosition(q0)
    model.update()
    box_pose = np.eye(4)
    box_pose[:3, 3] = [0.69, 0.25, 0.44]  # its top 1 cm below the flange
    box = mot.sim.Box("box", [0.12, 0.12, 0.12], box_pose)
    flange = Cartesian(model, "attachment_site", name="Flange")
    flange.setLambda(10.0)
    posture, smooth = Postural(model), MinimumAcceleration(model)
    posture.setLambda(1.0)
    smooth.setWeight(1e-2)
    limits = JointLimits(model, DT)
    limits.setAccelerationLimits(A_MAX)
    limits.setBoundCommand(True)
    limits.setLimits(model.qMin() + 0.02, model.qMax() - 0.02)
    vlimits = VelocityLimits(model)
    vlimits.setLimits(np.full(model.nv(), 1.5))  # rad/s: the MJCF has none
    alimits = AccelerationLimits(model, DT, A_MAX, [limits, vlimits])
    geometry = mot.collision.RobotGeometry(model, IIWA)  # the file's collision spheres
    dampers = CollisionAvoidance(model, geometry, [mot.collision.Shape.box(box.size, box_pose)], d_s=0.03, d_i=0.15,
                                 xi=0.2)
    dampers.setWithin([alimits])
    stack = (flange % [0, 1, 2]) / (posture + smooth) << limits << vlimits << alimits
    if avoid:
        stack = stack << dampers
    stack = mot.stack.AutoStack(stack)
    sim = servos(IIWA, model, [], 10000.0, 200.0, boxes=[box], dt=DT)
    solver = mot.solvers.Ihqp(stack, mot.solvers.IhqpOptions(regularization=1e-3))
    start, closest = flange.reference().copy(), [np.inf]

    def move(k):
        s, ds = minimum_jerk(k * DT, 0.5, 3.0)
        T = start.copy()
        T[:3, 3] += s * np.array(offset)
        flange.setReference(T, np.concatenate([ds * np.array(offset), np.zeros(3)]))
        dampers.update()  # measured even when it does not constrain
        closest[0] = min(closest[0], dampers.minimumDistance())

    r = velocity_loop(model, sim, stack, solver, q0, seconds, DT, move)
    final = np.linalg.norm(flange.pose()[:3, 3] - (start[:3, 3] + np.array(offset)))
    return dict(r, model=model, sim=sim, closest=closest[0], flange_error=final)


if __name__ == "__main__":
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 5.0
    r, free = run(seconds), run(seconds, avoid=False)
    print(f"iiwa14 from Python: closest approach {r['closest']:.4f} m with CollisionAvoidance ({free['closest']:.4f} m "
          f"without), flange {r['flange_error'] * 1e3:.3f} mm from its target, {r['failed']} failed cycles")

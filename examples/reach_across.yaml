# COMAN reaches across its body with its left hand, standing (floating base, 1 kHz): the wrist's target moves
# 0.4 m to the right, through the trunk. SelfCollision (mot/constraints/velocity/self_collision.h: the URDF's
# feet boxes, capsules fitted on every other link, pairs filtered by the SRDF) stops the forearm and hand at
# d_s = 2 cm from the trunk; the wrist task is then unattainable, and the summary says how close it came.
#
#     mot sim examples/reach_across.yaml --out out/reach --html        # MuJoCo physics, and the 3-D replay
#     mot run examples/reach_across.yaml --out out/reach                # kinematic closed loop
#     (SelfCollision: {..., active: false} keeps measuring the distances but no longer constrains: the arm
#      then goes through the trunk, <name>_distance < 0 in the log.)
model:
  urdf: ../../shared/models/coman/coman_floating_base.urdf
  srdf: ../../shared/models/coman/coman_floating_base.srdf
  initial_configuration:
    LKneeSag: 0.4
    RKneeSag: 0.4
    LHipSag: -0.2
    RHipSag: -0.2
    LAnkSag: -0.2
    RAnkSag: -0.2
    LShSag: -0.3
    RShSag: -0.3
    LElbj: -0.9
    RElbj: -0.9

tasks:
  LFoot:   {type: Cartesian, link: l_sole, lambda: 50}
  RFoot:   {type: Cartesian, link: r_sole, lambda: 50}
  Upright: {type: Cartesian, link: Waist, lambda: 50, indices: [3, 4, 5]}
  CoM:     {type: CoM, lambda: 20, indices: [0, 1]}
  LWrist:  {type: Cartesian, link: l_wrist, base_link: Waist, lambda: 10, indices: [0, 1, 2]}
  Posture: {type: Postural, lambda: 5}
  Smooth:  {type: MinimumAcceleration, weight: 1.0e-2}

constraints:
  JointLimits:        {type: JointLimits, a_max: 50, margin: 0.02, bound: command}
  VelocityLimits:     {type: VelocityLimits}
  AccelerationLimits: {type: AccelerationLimits, a_max: 50, within: [JointLimits, VelocityLimits]}
  SelfCollision:      {type: SelfCollision, d_s: 0.02, d_i: 0.10, xi: 0.2, within: [AccelerationLimits]}

stack: "((LFoot + RFoot + Upright) / CoM / LWrist / (Posture + Smooth)) << JointLimits << VelocityLimits << AccelerationLimits << SelfCollision"

solver: {type: iHQP, regularization: 1.0e-3}

sim:
  substeps: 2
  contacts: [l_sole, r_sole]
  kp: 3000
  kd: 30

run:
  dt: 0.001
  duration: 4
  trajectories:
    - {task: LWrist, offset: [-0.2, -0.35, 0.1], start: 0.5, duration: 2.5, profile: minimum_jerk}

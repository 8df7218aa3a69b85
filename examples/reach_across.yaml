# COMAN reaches across its body with its left hand, standing (floating base, 1 kHz): the wrist's target (relative
# to the Waist) moves 0.35 m to the right and 0.2 m back, into the trunk. SelfCollision
# (mot/constraints/velocity/self_collision.h: the URDF's feet boxes, capsules fitted on every other link, pairs
# filtered by the SRDF) keeps every pair at least d_s = 2 cm apart: COMAN turns its waist and passes the hand in
# front of its trunk (closest approach 0.0203 m, in mot run and in mot sim). The acceleration limits are 50 rad/s²:
# with 20, 230 of the 4001 cycles find the damper and the acceleration box incompatible (48 with 50; each gets
# the safe fallback, see collision_damper.h).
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

# The squat one would run on COMAN (floating base, 1 kHz): the founding paper's four levels (feet / CoM /
# wrists / posture, examples/squat_paper.yaml has the paper's literal Listing 1) plus what a robot needs to
# move smoothly and safely. COMAN squats 0.2 m from a crouched start, pushing its knees into their limit.
#
#     mot run examples/squat.yaml --out out/squat --mat       # kinematic closed loop
#     mot sim examples/squat.yaml --out out/squat_sim         # MuJoCo physics, position-servoed joints
#
# What differs from the paper's stack, and why:
#  - a_max = 20 rad/s² on every joint, three ways that cannot contradict each other (see
#    mot/constraints/velocity/acceleration_limits.h): AccelerationLimits |v − v_prev| ≤ a_max·dt yields to
#    JointLimits, whose viability bounds (a_max: the same value) keep every joint able to brake before its
#    limit, and to VelocityLimits. 20 rad/s² moves the squat's joints (≤ 1 rad/s², peak) unhindered; it
#    removes only the cycle-to-cycle jumps (0.02 rad/s per cycle at most instead of 8).
#  - JointLimits keeps 0.02 rad from the URDF's limits (a servo deflects by ~7 mrad under the knee's load)
#    and bounds the COMMAND (the integrated IK output the servos track), not the measured joint: in mot sim
#    the servo's lag would otherwise let the command run past a limit. In mot run both are the same.
#  - the trunk stays upright (Upright, with the feet): with the knees at their limit, a CoM reference
#    below what the legs reach cannot be chased by pitching the trunk forward, which topples the robot.
#  - the CoM level may not use the arms (disabled_joints): the arms belong to the wrists level, so that a
#    CoM the knees can no longer lower does not swing them.
#  - regularization 1e-3 (the paper's 1e-8 is only a tie-breaker): every level is damped where its task
#    is near-singular (a straight knee), instead of swinging the joint through the singularity at the
#    acceleration limit. It changes nothing measurable in this squat; on random whole-body targets it
#    raises the rate of convergence from 88 % to 92 % (tests/scenarios/random_targets_test.cpp).
#  - the posture level carries a small MinimumAcceleration term (weight 1e-2): where the higher levels
#    leave freedom, the motion continues the previous one instead of jumping to the posture's target.
model:
  urdf: ../../shared/models/coman/coman_floating_base.urdf
  initial_configuration:        # a crouched start (knees bent 1 rad)
    LKneeSag: 1.0
    RKneeSag: 1.0
    LHipSag: -0.5
    RHipSag: -0.5
    LAnkSag: -0.5
    RAnkSag: -0.5

tasks:
  LFoot:   {type: Cartesian, link: l_sole, lambda: 50}
  RFoot:   {type: Cartesian, link: r_sole, lambda: 50}
  CoM:
    type: CoM
    lambda: 50
    disabled_joints: [WaistLat, WaistSag, WaistYaw,
                      LShSag, LShLat, LShYaw, LElbj, LForearmPlate, LWrj1, LWrj2,
                      RShSag, RShLat, RShYaw, RElbj, RForearmPlate, RWrj1, RWrj2]
  Upright: {type: Cartesian, link: Waist, lambda: 50, indices: [3, 4, 5]}   # the trunk's orientation only
  LWrist:  {type: Cartesian, link: l_wrist, base_link: Waist, lambda: 50}
  RWrist:  {type: Cartesian, link: r_wrist, base_link: Waist, lambda: 50}
  Posture: {type: Postural, lambda: 5}
  Smooth:  {type: MinimumAcceleration, weight: 1.0e-2}

constraints:
  JointLimits:        {type: JointLimits, a_max: 20, margin: 0.02, bound: command}
  VelocityLimits:     {type: VelocityLimits}
  AccelerationLimits: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}

stack: "((LFoot + RFoot + Upright) / CoM / (LWrist + RWrist) / (Posture + Smooth)) << JointLimits << VelocityLimits << AccelerationLimits"

solver: {type: iHQP, regularization: 1.0e-3}   # damped near singularities (straight knees), see below

sim:                     # mot sim: MuJoCo physics, one position servo per joint (URDF collision boxes: the feet)
  substeps: 2
  contacts: [l_sole, r_sole]
  kp: 3000               # N m/rad, torques saturated at the URDF effort (50 N m; wrists 5 N m)
  kd: 30                 # N m s/rad

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.2], start: 0, duration: 4, profile: minimum_jerk}

# PAL Talos (example-robot-data's URDF and SRDF as shipped: 32 joints, 90 kg, STL collision meshes) squats 0.15 m
# from its SRDF's half-sitting pose with the robot stack of examples/squat.yaml, in MuJoCo's physics: its
# collision meshes (their convex hulls) are the feet and the rest, its joints keep the URDF's ranges, damping
# and friction (the arms: 1 N m s/rad and 1 N m).
#
#     mot sim examples/talos_squat.yaml --out out/talos_squat --html
model:
  urdf: ../../shared/models/example-robot-data/robots/talos_data/robots/talos_reduced.urdf
  srdf: ../../shared/models/example-robot-data/robots/talos_data/srdf/talos.srdf
  floating_base: true             # the URDF has none (Pinocchio's users add a free flyer the same way)
  initial_configuration:          # the SRDF's half_sitting
    torso_2_joint: 0.006761
    arm_left_1_joint: 0.25847
    arm_left_2_joint: 0.173046
    arm_left_3_joint: -0.0002
    arm_left_4_joint: -0.525366
    arm_left_7_joint: 0.1
    arm_right_1_joint: -0.25847
    arm_right_2_joint: -0.173046
    arm_right_3_joint: 0.0002
    arm_right_4_joint: -0.525366
    arm_right_7_joint: 0.1
    leg_left_3_joint: -0.411354
    leg_left_4_joint: 0.859395
    leg_left_5_joint: -0.448041
    leg_left_6_joint: -0.001708
    leg_right_3_joint: -0.411354
    leg_right_4_joint: 0.859395
    leg_right_5_joint: -0.448041
    leg_right_6_joint: -0.001708

tasks:
  LFoot:   {type: Cartesian, link: left_sole_link, lambda: 50}
  RFoot:   {type: Cartesian, link: right_sole_link, lambda: 50}
  Upright: {type: Cartesian, link: base_link, lambda: 50, indices: [3, 4, 5]}
  CoM:
    type: CoM
    lambda: 50
    disabled_joints: [torso_1_joint, torso_2_joint, head_1_joint, head_2_joint,
                      arm_left_1_joint, arm_left_2_joint, arm_left_3_joint, arm_left_4_joint, arm_left_5_joint,
                      arm_left_6_joint, arm_left_7_joint, gripper_left_joint,
                      arm_right_1_joint, arm_right_2_joint, arm_right_3_joint, arm_right_4_joint, arm_right_5_joint,
                      arm_right_6_joint, arm_right_7_joint, gripper_right_joint]
  Posture: {type: Postural, lambda: 5}
  Smooth:  {type: MinimumAcceleration, weight: 1.0e-2}

constraints:
  JointLimits:        {type: JointLimits, a_max: 20, margin: 0.02, bound: command}
  VelocityLimits:     {type: VelocityLimits}
  AccelerationLimits: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}

stack: "((LFoot + RFoot + Upright) / CoM / (Posture + Smooth)) << JointLimits << VelocityLimits << AccelerationLimits"

solver: {type: iHQP, regularization: 1.0e-3}

sim:
  substeps: 2
  contacts: [left_sole_link, right_sole_link]   # the feet: their collision meshes' hulls
  kp: 20000              # N m/rad: 90 kg on the knees (at 3000 they deflect 0.09 rad, and a foot lifts)
  kd: 400

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.15], start: 0.5, duration: 3.5, profile: minimum_jerk}

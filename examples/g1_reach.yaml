# Unitree G1 (MuJoCo Menagerie's MJCF as shipped) stands and reaches 0.2 m forward and 0.1 m up with its left hand,
# its palm's position a task between the CoM and the posture (the stack of examples/g1_squat.yaml).
#
#     mot sim examples/g1_reach.yaml --out out/g1_reach --html    # MuJoCo physics: the file's own geoms,
#                                                                # joint damping, friction and armature
model:
  mjcf: ../../shared/models/menagerie/unitree_g1/scene.xml
  initial_configuration:        # knees bent: straight knees make the CoM's height a singular direction
    left_hip_pitch_joint: -0.3
    right_hip_pitch_joint: -0.3
    left_knee_joint: 0.6
    right_knee_joint: 0.6
    left_ankle_pitch_joint: -0.3
    right_ankle_pitch_joint: -0.3
    left_elbow_pitch_joint: 0.5
    right_elbow_pitch_joint: 0.5
    left_two_joint: 0.1          # the fingers: their ranges end at 0
    left_four_joint: -0.1
    left_six_joint: -0.1
    right_two_joint: -0.1
    right_four_joint: 0.1
    right_six_joint: 0.1

tasks:
  LFoot:   {type: Cartesian, link: left_foot, lambda: 50}
  RFoot:   {type: Cartesian, link: right_foot, lambda: 50}
  Upright: {type: Cartesian, link: pelvis, lambda: 50, indices: [3, 4, 5]}
  CoM:
    type: CoM
    lambda: 50
    disabled_joints: [torso_joint,
                      left_shoulder_pitch_joint, left_shoulder_roll_joint, left_shoulder_yaw_joint,
                      left_elbow_pitch_joint, left_elbow_roll_joint,
                      right_shoulder_pitch_joint, right_shoulder_roll_joint, right_shoulder_yaw_joint,
                      right_elbow_pitch_joint, right_elbow_roll_joint]
  LPalm:   {type: Cartesian, link: left_palm, base_link: pelvis, lambda: 10, indices: [0, 1, 2]}
  Posture: {type: Postural, lambda: 5}
  Smooth:  {type: MinimumAcceleration, weight: 1.0e-2}

constraints:
  JointLimits:        {type: JointLimits, a_max: 20, margin: 0.02, bound: command}
  VelocityLimits:     {type: VelocityLimits}
  AccelerationLimits: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}

stack: "((LFoot + RFoot + Upright) / CoM / LPalm / (Posture + Smooth)) << JointLimits << VelocityLimits << AccelerationLimits"

solver: {type: iHQP, regularization: 1.0e-3}

sim:
  substeps: 2
  contacts: [left_foot, right_foot]   # the ankle-roll sites; the feet touch with the file's 4 spheres each
  kp: 3000
  kd: 150              # N m s/rad: with 30 the light legs rock from foot to foot on their point-like feet (4 spheres of 1 mm each)

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: LPalm, offset: [0.2, 0, 0.1], start: 0.5, duration: 2.5, profile: minimum_jerk}

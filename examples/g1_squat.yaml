# Unitree G1 (MuJoCo Menagerie's MJCF as shipped: 37 hinge joints, floating base) stands, then squats with the
# robot stack of examples/squat.yaml, asked 0.3 m down: further than its legs reach with the feet flat. Its
# ankles' dorsiflexion (−0.68 rad) stops it; the knees' 2.54 rad limit is out of reach with flat feet.
#
#     mot sim examples/g1_squat.yaml --out out/g1_squat --html    # MuJoCo physics: the file's own geoms,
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
  contacts: [left_foot, right_foot]   # the ankle-roll sites; the feet touch with the file's 4 spheres each
  kp: 3000
  kd: 150              # N m s/rad: with 30 the light legs rock from foot to foot on their point-like feet (4 spheres of 1 mm each)

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.2], start: 0.5, duration: 3.5, profile: minimum_jerk}

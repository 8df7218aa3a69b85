# Unitree G1 (Menagerie's MJCF as shipped) under the torque stack of examples/torque_squat.yaml: inverse
# dynamics x = [q̈ ; wrenches], its torques on MuJoCo's motors. It stands 0.5 s, then squats 0.1 m (at 0.12 m
# its ankles reach their dorsiflexion limit, and the stack then throws the robot off its feet: see the note
# of issue 24).
#
#     mot sim examples/g1_torque_squat.yaml --out out/g1_torque_squat --html
#
# The model is the file's: its armature is in M, its joint damping in the torques (M q̈ + h + D v); its
# joint friction (frictionloss 0.1 N m) is not compensated. The contact frames are the ankle-roll sites,
# 3 cm above the four contact spheres of each foot (x from −0.06 to 0.13 m, y ±0.02 m): the CoP rectangle
# is the spheres' hull, a little inside.
model:
  mjcf: ../../shared/models/menagerie/unitree_g1/scene.xml
  initial_configuration:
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

variables: inverse_dynamics
contacts: {links: [left_foot, right_foot]}

tasks:
  LSole: {type: Contact, link: left_foot}
  RSole: {type: Contact, link: right_foot}
  Upright: {type: Cartesian, link: pelvis, kp: 100, indices: [3, 4, 5]}
  CoM:
    type: CoM
    kp: 100
    disabled_joints: [torso_joint,
                      left_shoulder_pitch_joint, left_shoulder_roll_joint, left_shoulder_yaw_joint,
                      left_elbow_pitch_joint, left_elbow_roll_joint,
                      right_shoulder_pitch_joint, right_shoulder_roll_joint, right_shoulder_yaw_joint,
                      right_elbow_pitch_joint, right_elbow_roll_joint]
  Posture: {type: Postural, kp: 100}
  Forces: {type: Regularization, weight: 1e-4}

constraints:
  Dynamics: {type: DynamicFeasibility}
  JointLimits: {type: JointLimits, a_max: 20, margin: 0.005}
  TorqueLimits: {type: TorqueLimits}               # the file's motors' ctrlrange (legs 88-139 N m, hands 0.7)
  CoP: {type: CoP, rectangle: [-0.05, 0.12, -0.015, 0.015]}
  FrictionCones: {type: FrictionCones, mu: 0.8}

stack: "(LSole + RSole + Upright) / CoM / (Posture + Forces) << Dynamics << JointLimits << TorqueLimits << CoP << FrictionCones"

solver: {type: iHQP, regularization: 1e-12}

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.1], start: 0.5, duration: 4, profile: minimum_jerk}

sim:
  contacts: [left_foot, right_foot]

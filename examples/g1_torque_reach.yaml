# Unitree G1 (Menagerie's MJCF as shipped) reaches 0.2 m forward and 0.1 m up with its left palm, standing, under
# the torque stack of examples/g1_torque_squat.yaml, the palm's position a level between the CoM and the posture:
# inverse dynamics x = [q̈ ; wrenches], its torques on MuJoCo's motors.
#
#     mot sim examples/g1_torque_reach.yaml --out out/g1_torque_reach --html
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
  LPalm: {type: Cartesian, link: left_palm, base_link: pelvis, kp: 400, indices: [0, 1, 2]}   # stiff: the arm joints' friction (0.1 N m) is not compensated
  Posture: {type: Postural, kp: 100}
  Forces: {type: Regularization, weight: 1e-4}

constraints:
  Dynamics: {type: DynamicFeasibility}
  JointLimits: {type: JointLimits, a_max: 20, margin: 0.005}
  TorqueLimits: {type: TorqueLimits}               # the file's motors' ctrlrange (legs 88-139 N m, hands 0.7)
  CoP: {type: CoP, rectangle: [-0.05, 0.12, -0.015, 0.015]}
  FrictionCones: {type: FrictionCones, mu: 0.8}

stack: "(LSole + RSole + Upright) / CoM / LPalm / (Posture + Forces) << Dynamics << JointLimits << TorqueLimits << CoP << FrictionCones"

solver: {type: iHQP, regularization: 1e-12}

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: LPalm, offset: [0.2, 0, 0.1], start: 0.5, duration: 2.5, profile: minimum_jerk}

sim:
  contacts: [left_foot, right_foot]

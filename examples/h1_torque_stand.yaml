# Unitree H1 (MuJoCo Menagerie's MJCF as shipped: 19 hinge joints, 5 per leg, no ankle roll) stands 5 s under
# the torque stack of examples/torque_squat.yaml: inverse dynamics x = [q̈ ; wrenches], its torques on MuJoCo's
# motors.
#
#     mot sim examples/h1_torque_stand.yaml --out out/h1_stand --html
#
# What differs from a 6-joint leg, and why:
#  - each foot's Contact task leaves the roll free (indices [0, 1, 2, 4, 5]): a 5-joint leg cannot roll its
#    foot against its pelvis, so two 6-D contacts and the upright pelvis leave the base one direction, and
#    the near-singular rows throw the torques to their limits from the second cycle (it fell within 1 s).
#    The ground keeps the feet flat; the CoP rectangle bounds the roll torque it must supply.
#  - the contact frames are the ankle bodies, 7 cm above the feet's three contact capsules (x from −0.05 to
#    0.155 m, their hull only ±0.014 m wide at the heel): the CoP rectangle is inside that hull.
model:
  mjcf: ../../shared/models/menagerie/unitree_h1/scene.xml
  initial_configuration:        # knees bent: straight knees make the CoM's height a singular direction
    left_hip_pitch: -0.2
    right_hip_pitch: -0.2
    left_knee: 0.4
    right_knee: 0.4
    left_ankle: -0.2
    right_ankle: -0.2

variables: inverse_dynamics
contacts: {links: [left_ankle_link, right_ankle_link]}

tasks:
  LSole: {type: Contact, link: left_ankle_link, indices: [0, 1, 2, 4, 5]}
  RSole: {type: Contact, link: right_ankle_link, indices: [0, 1, 2, 4, 5]}
  Upright: {type: Cartesian, link: pelvis, kp: 100, indices: [3, 4, 5]}
  CoM:
    type: CoM
    kp: 100
    disabled_joints: [torso, left_shoulder_pitch, left_shoulder_roll, left_shoulder_yaw, left_elbow,
                      right_shoulder_pitch, right_shoulder_roll, right_shoulder_yaw, right_elbow]
  Posture: {type: Postural, kp: 100}
  Forces: {type: Regularization, weight: 1e-4}

constraints:
  Dynamics: {type: DynamicFeasibility}
  JointLimits: {type: JointLimits, a_max: 20, margin: 0.005}
  TorqueLimits: {type: TorqueLimits}               # the file's motors' ctrlrange (legs 40-300 N m)
  CoP: {type: CoP, rectangle: [-0.02, 0.12, -0.008, 0.008]}
  FrictionCones: {type: FrictionCones, mu: 0.8}

stack: "(LSole + RSole + Upright) / CoM / (Posture + Forces) << Dynamics << JointLimits << TorqueLimits << CoP << FrictionCones"

solver: {type: iHQP, regularization: 1e-12}

run:
  dt: 0.001
  duration: 5

sim:
  contacts: [left_ankle_link, right_ankle_link]

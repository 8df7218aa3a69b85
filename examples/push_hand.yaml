# COMAN standing, its left hand compliant: a 15 N downward push on the left forearm's force-torque sensor (l_arm_ft,
# the SRDF group force_torque_sensors) for 1.5 s, in mot sim. The simulated sensor feels the push,
# CartesianAdmittance moves the hand's reference at C·(F − K δ): the hand gives way by F/K = 3 cm along
# the push and comes back when it ends, while the feet and the CoM hold (the push is a small fraction of
# COMAN's weight).
#     mot sim examples/push_hand.yaml --out out/push --html
model:
  urdf: ../../shared/models/coman/coman_floating_base.urdf
  srdf: ../../shared/models/coman/coman_floating_base.srdf
  initial_configuration:        # slightly crouched, the left elbow bent (the push has a lever to act on)
    LKneeSag: 0.6
    RKneeSag: 0.6
    LHipSag: -0.3
    RHipSag: -0.3
    LAnkSag: -0.3
    RAnkSag: -0.3
    LShSag: -0.3
    LShLat: 0.3
    LElbj: -1.2

tasks:
  LFoot:   {type: Cartesian, link: l_sole, lambda: 50}
  RFoot:   {type: Cartesian, link: r_sole, lambda: 50}
  CoM:
    type: CoM
    lambda: 20
    disabled_joints: [WaistLat, WaistSag, WaistYaw,
                      LShSag, LShLat, LShYaw, LElbj, LForearmPlate, LWrj1, LWrj2,
                      RShSag, RShLat, RShYaw, RElbj, RForearmPlate, RWrj1, RWrj2]
  Upright: {type: Cartesian, link: Waist, lambda: 50, indices: [3, 4, 5]}
  # The hand's position yields: C = 0.01 m/(N s), K = 500 N/m (time constant 1/(C K) = 0.2 s). Its
  # position rows only (indices): the sensor frame is on the forearm, behind 5 arm joints, too few to hold
  # its orientation too without bending the waist.
  LHand:
    type: CartesianAdmittance
    link: l_arm_ft
    sensor: l_arm_ft
    base_link: Waist
    lambda: 20
    indices: [0, 1, 2]
    compliance: [0.01, 0.01, 0.01, 0, 0, 0]
    stiffness: [500, 500, 500, 0, 0, 0]
    cutoff: 10
  RWrist:  {type: Cartesian, link: r_wrist, base_link: Waist, lambda: 20}
  Posture: {type: Postural, lambda: 5}

constraints:
  JointLimits:        {type: JointLimits, a_max: 20, margin: 0.02, bound: command}
  VelocityLimits:     {type: VelocityLimits}
  AccelerationLimits: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}

stack: "((LFoot + RFoot + Upright) / CoM / (LHand + RWrist) / Posture) << JointLimits << VelocityLimits << AccelerationLimits"

solver: {type: iHQP, regularization: 1.0e-3}

sim:
  contacts: [l_sole, r_sole]

run:
  dt: 0.001
  duration: 3
  external_wrenches:   # world axes: pressing the hand down, as on a table (a forward push twists the feet)
    - {link: l_arm_ft, force: [0, 0, -15], start: 0.5, duration: 1.5}

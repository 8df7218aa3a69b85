# Unitree Go1 (example-robot-data's URDF and SRDF as shipped: 12 joints, point feet) stands on its four feet
# under the torque stack: inverse dynamics x = [q̈ ; four contact forces], its torques on MuJoCo's motors. It
# holds its SRDF's standing pose 1 s, then lowers its trunk 5 cm and brings it back.
#
#     mot sim examples/go1_torque_stand.yaml --out out/go1_stand --html
#
# Point contacts (mot/force/contacts.h: a force, no torque) at the foot frames, the centres of the feet's
# 2 cm collision spheres; the cones keep each force within μ = 0.8 of the ground's normal.
model:
  urdf: ../../shared/models/example-robot-data/robots/go1_description/urdf/go1.urdf
  srdf: ../../shared/models/example-robot-data/robots/go1_description/srdf/go1.srdf
  floating_base: true
  initial_configuration:          # the SRDF's standing
    FL_thigh_joint: 0.8
    FR_thigh_joint: 0.8
    RL_thigh_joint: 0.8
    RR_thigh_joint: 0.8
    FL_calf_joint: -1.853
    FR_calf_joint: -1.853
    RL_calf_joint: -1.853
    RR_calf_joint: -1.853

variables: inverse_dynamics
contacts: {links: [FL_foot, FR_foot, RL_foot, RR_foot], type: point}

tasks:
  FL: {type: Contact, link: FL_foot}
  FR: {type: Contact, link: FR_foot}
  RL: {type: Contact, link: RL_foot}
  RR: {type: Contact, link: RR_foot}
  Trunk: {type: Cartesian, link: trunk, kp: 100, indices: [3, 4, 5]}   # level
  CoM: {type: CoM, kp: 100}
  Posture: {type: Postural, kp: 100}
  Forces: {type: Regularization, weight: 1e-4}

constraints:
  Dynamics: {type: DynamicFeasibility}
  JointLimits: {type: JointLimits, a_max: 20, margin: 0.005}
  TorqueLimits: {type: TorqueLimits}               # the URDF's efforts (23.7 N m; knees 35.55)
  FrictionCones: {type: FrictionCones, mu: 0.8, normal: [0, 0, 1]}   # the ground's: the foot frames turn with the calves

stack: "(FL + FR + RL + RR + Trunk) / CoM / (Posture + Forces) << Dynamics << JointLimits << TorqueLimits << FrictionCones"

solver: {type: iHQP, regularization: 1e-12}

run:
  dt: 0.001
  duration: 4
  trajectories:
    - {task: CoM, offset: [0, 0, -0.05], start: 1, duration: 1.5, profile: minimum_jerk}

sim:
  contacts: [FL_foot, FR_foot, RL_foot, RR_foot]

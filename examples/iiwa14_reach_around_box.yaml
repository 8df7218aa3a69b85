# KUKA iiwa 14 (MuJoCo Menagerie's MJCF as shipped: fixed base, its collision spheres) moves its flange 0.5 m
# sideways past a 0.12 m box standing in the straight path: CollisionAvoidance (velocity dampers between its
# spheres and the world's boxes) keeps every sphere at least d_s = 3 cm from the box, and the flange goes
# around it to its target, in MuJoCo's physics.
#
#     mot sim examples/iiwa14_reach_around_box.yaml --out out/iiwa14 --html
model:
  mjcf: ../../shared/models/menagerie/kuka_iiwa_14/scene.xml
  initial_configuration: {joint2: 0.6, joint4: -1.2, joint6: 0.8}   # the flange at (0.69, 0, 0.51) m

world:
  boxes:
    - {name: box, size: [0.12, 0.12, 0.12], position: [0.69, 0.25, 0.44]}   # its top 1 cm below the flange

tasks:
  Flange:  {type: Cartesian, link: attachment_site, lambda: 10, indices: [0, 1, 2]}
  Posture: {type: Postural, lambda: 1}
  Smooth:  {type: MinimumAcceleration, weight: 1.0e-2}

constraints:
  JointLimits:        {type: JointLimits, a_max: 20, margin: 0.02, bound: command}
  VelocityLimits:     {type: VelocityLimits, limits: [1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5]}   # rad/s: the MJCF has none
  AccelerationLimits: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}
  Avoid:              {type: CollisionAvoidance, d_s: 0.03, d_i: 0.15, xi: 0.2, within: [AccelerationLimits]}

stack: "(Flange / (Posture + Smooth)) << JointLimits << VelocityLimits << AccelerationLimits << Avoid"

solver: {type: iHQP, regularization: 1.0e-3}

sim:
  kp: 10000
  kd: 200

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: Flange, offset: [0, 0.5, 0], start: 0.5, duration: 3, profile: minimum_jerk}

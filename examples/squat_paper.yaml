# The founding paper's whole-body velocity IK (its Listing 1), exactly as examples/squat_paper.cpp: COMAN (floating base) squats 0.2 m.
# Feet fixed in the world, CoM lowered 0.2 m over 4 s by a minimum-jerk ramp (then held 1 s), wrists kept
# w.r.t. the Waist, posture last, joint position and velocity limits on every level; 1 kHz.
#
# The stack one would run on the robot is examples/squat.yaml; this one chatters once the knees saturate.
#
#     mot solve examples/squat_paper.yaml
#     mot run examples/squat_paper.yaml --out out/squat --mat
#     mot run examples/squat_paper.yaml --out out/squat_ehqp --solver eHQP    # eHQP ignores the limits
#     mot sim examples/squat_paper.yaml --out out/squat_sim                    # in MuJoCo's physics
model:
  urdf: ../../shared/models/coman/coman_floating_base.urdf
  initial_configuration:        # a crouched start (knees bent 1 rad): the squat pushes the knees into their limit
    LKneeSag: 1.0
    RKneeSag: 1.0
    LHipSag: -0.5
    RHipSag: -0.5
    LAnkSag: -0.5
    RAnkSag: -0.5

tasks:
  LFoot:   {type: Cartesian, link: l_sole, lambda: 50}
  RFoot:   {type: Cartesian, link: r_sole, lambda: 50}
  CoM:     {type: CoM, lambda: 50}
  LWrist:  {type: Cartesian, link: l_wrist, base_link: Waist, lambda: 50}
  RWrist:  {type: Cartesian, link: r_wrist, base_link: Waist, lambda: 50}
  Posture: {type: Postural, lambda: 5}

constraints:
  JointLimits:    {type: JointLimits}        # dt: run.dt
  VelocityLimits: {type: VelocityLimits}

stack: "((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits"

solver: {type: iHQP}

sim:                      # mot sim only (the simulator, not the stack): as examples/squat.yaml
  substeps: 2
  contacts: [l_sole, r_sole]
  kp: 3000
  kd: 30

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.2], start: 0, duration: 4, profile: minimum_jerk}

# COMAN under torque control: whole-body inverse dynamics, x = [q̈ (35) ; wrench:l_sole (6) ; wrench:r_sole (6)]
# (variables: inverse_dynamics). Every task and constraint acts on its own blocks (mot/stack/layout.h): the
# contacts and the CoM on q̈, the regularisation, cones and CoP on the wrenches, the floating-base dynamics
# and the torque limits on both. It is tests/common/id_problem.cpp's IdProblem(Options::squat()) with this
# file's posture: tests/io/id_equivalence_test.cpp checks they agree to 1e-12.
#
# The founding paper's squat under torque control: the CoM reference goes down 0.2 m in 4 s, deeper than
# COMAN's legs reach with its trunk upright. The knees arrive at their limit (1.92 rad) with the CoM
# 0.134 m down, the lowest the legs put an upright pelvis over the fixed feet. They stop there (JointLimits,
# viable at 20 rad/s²), and the CoM level stays unattained, the robot still. What keeps it standing where a CoM task alone folds the waist and pitches the pelvis
# (0.95 rad: a fall): the pelvis held upright with the feet (Upright), and the CoM task given only the legs
# (disabled_joints: a CoM the legs cannot lower is not chased with the waist and the arms).
#
#     mot solve examples/torque_squat.yaml                        # one cycle: q̈, the wrenches, the torques
#     mot sim examples/torque_squat.yaml --out out/torque_squat   # 5 s in MuJoCo on torque motors
model:
  urdf: ../../shared/models/coman/coman_floating_base.urdf
  initial_configuration:              # knees and hips slightly bent, the soles level
    LHipSag: -0.25
    RHipSag: -0.25
    LKneeSag: 0.5
    RKneeSag: 0.5
    LAnkSag: -0.25
    RAnkSag: -0.25

variables: inverse_dynamics
contacts: {links: [l_sole, r_sole]}

tasks:
  LSole: {type: Contact, link: l_sole}                 # J q̈ + J̇ v = 0
  RSole: {type: Contact, link: r_sole}
  Upright: {type: Cartesian, link: Waist, kp: 100, indices: [3, 4, 5]}   # the pelvis's orientation
  CoM:                                                 # c̈ = c̈_ref + K_d (ċ_ref − ċ) + K_p (c_ref − c)
    type: CoM
    kp: 100
    disabled_joints: [WaistLat, WaistSag, WaistYaw,
                      LShSag, LShLat, LShYaw, LElbj, LForearmPlate, LWrj1, LWrj2,
                      RShSag, RShLat, RShYaw, RElbj, RForearmPlate, RWrj1, RWrj2]
  Posture:                                             # the joints towards a bent posture
    type: Postural
    kp: 100
    reference: {LKneeSag: 1.0, RKneeSag: 1.0, LHipSag: -0.5, RHipSag: -0.5, LAnkSag: -0.5, RAnkSag: -0.5}
  Forces: {type: Regularization, weight: 1e-4}         # ½ 1e-4 ‖w‖²: the wrenches' tie-breaker

constraints:
  Dynamics: {type: DynamicFeasibility}                 # M_b q̈ + h_b = Σ J_bᵢᵀ wᵢ (the base's six rows)
  JointLimits: {type: JointLimits, a_max: 20, margin: 0.005}  # viable at 20 rad/s², 5 mrad inside the URDF
  TorqueLimits: {type: TorqueLimits}                   # |τ| within the URDF's effort limits
  CoP: {type: CoP, rectangle: [-0.1, 0.1, -0.05, 0.05]}  # the feet: 0.2 m x 0.1 m
  FrictionCones: {type: FrictionCones, mu: 0.8}

stack: "(LSole + RSole + Upright) / CoM / (Posture + Forces) << Dynamics << JointLimits << TorqueLimits << CoP << FrictionCones"

# Forces are hundreds of newtons: keep the ½λ‖x‖² tie-breaker's bias far below the tests' tolerances.
solver: {type: iHQP, regularization: 1e-12}

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.2], start: 0.5, duration: 4, profile: minimum_jerk}

# mot sim: MuJoCo's motors apply the solution's joint torques each cycle (inverse dynamics always runs on
# torque motors, from the measured state); the feet are boxes of the CoP's size.
sim:
  contacts: [l_sole, r_sole]
  foot_size: [0.2, 0.1]

# COMAN under torque control: whole-body inverse dynamics, x = [q̈ (35) ; wrench:l_sole (6) ; wrench:r_sole (6)]
# (variables: inverse_dynamics). Every task and constraint acts on its own blocks (mot/stack/layout.h): the
# contacts and the CoM on q̈, the regularisation, cones and CoP on the wrenches, the floating-base dynamics
# and the torque limits on both. The same problem as tests/common/id_problem.cpp, built from this file
# (tests/io/id_equivalence_test.cpp checks they agree to 1e-12), with the CoM going down 0.2 m in 4 s.
#
#     mot solve examples/torque_squat.yaml          # one cycle: q̈, the wrenches and the joint torques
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
  CoM: {type: CoM, kp: 100}                            # c̈ = c̈_ref + K_d (ċ_ref − ċ) + K_p (c_ref − c)
  Posture: {type: Postural, kp: 100}                   # the joints towards the initial posture
  Forces: {type: Regularization, weight: 1e-4}         # ½ 1e-4 ‖w‖²: the wrenches' tie-breaker

constraints:
  Dynamics: {type: DynamicFeasibility}                 # M_b q̈ + h_b = Σ J_bᵢᵀ wᵢ (the base's six rows)
  TorqueLimits: {type: TorqueLimits}                   # |τ| within the URDF's effort limits
  CoP: {type: CoP, rectangle: [-0.1, 0.1, -0.05, 0.05]}  # the feet: 0.2 m x 0.1 m
  FrictionCones: {type: FrictionCones, mu: 0.8}

stack: "(LSole + RSole) / CoM / (Posture + Forces) << Dynamics << TorqueLimits << CoP << FrictionCones"

# Forces are hundreds of newtons: keep the ½λ‖x‖² tie-breaker's bias far below the tests' tolerances.
solver: {type: iHQP, regularization: 1e-12}

run:
  dt: 0.001
  duration: 5
  trajectories:
    - {task: CoM, offset: [0, 0, -0.2], start: 0.5, duration: 4, profile: minimum_jerk}

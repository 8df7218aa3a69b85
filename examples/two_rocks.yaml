# The founding paper's contact force optimisation, exactly as examples/two_rocks.cpp (its iHQP problem): COMAN
# standing on two rocks (ankle rolls ±45°). The contact wrenches must compensate gravity with zero
# angular-momentum rate, inside friction cones (μ = 0.5, per-axis pyramid) and wrench limits (±300).
#
#     mot solve examples/two_rocks.yaml
#     mot run examples/two_rocks.yaml --out out/two_rocks                           # the wrench table
#     mot solve examples/two_rocks.yaml --solver eHQP --stack CoM                   # without cones: they slip
model:
  urdf: ../../shared/models/coman/coman_floating_base.urdf
  initial_configuration:
    LAnkLat: 0.7853981633974483     # π/4
    RAnkLat: -0.7853981633974483

contacts: {links: [l_sole, r_sole], type: surface}

tasks:
  CoM: {type: CoM}                   # m (c̈ − g) = Σ f,  k̇ = 0

constraints:
  FrictionCones: {type: FrictionCones, mu: 0.5, linearization: per_axis}
  WrenchLimits:  {type: WrenchLimits, limit: 300}

stack: "CoM << (FrictionCones + WrenchLimits)"

# Forces are ~100 N: keep the ½λ‖x‖² tie-breaker's bias below 1e-6 N.
solver: {type: iHQP, regularization: 1e-12}

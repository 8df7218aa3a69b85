#pragma once
// A one-level COMAN stack that pits an equality on the left knee's velocity against VelocityLimits: a
// posture (v = 0) << KneeEquality (v_knee = equality_fraction · v_max) << VelocityLimits (limit_scale · v_max).
// With equality_fraction > limit_scale the level is Infeasible and the conflict is exactly
// {KneeEquality[0], VelocityLimits[LKneeSag].upper}; below it the equality blocks the posture. Shared by the
// diagnostics tests and bench/diagnostics_bench.cpp.
#include <memory>

#include "mot/model/model_interface.h"
#include "mot/stack/auto_stack.h"

namespace mot::testing {

struct KneeConflict {
  std::shared_ptr<mot::model::ModelInterface> model;  ///< at its neutral configuration, updated
  std::unique_ptr<mot::stack::AutoStack> stack;       ///< updated
  double v_max = 0;                                   ///< the knee's velocity limit (rad/s)

  KneeConflict(double equality_fraction, double limit_scale);
};

}  // namespace mot::testing

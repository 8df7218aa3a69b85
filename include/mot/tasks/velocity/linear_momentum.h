#pragma once
// LinearMomentum: the robot's linear momentum P = m ċ = A_G,lin v (kg m/s, world frame), to b = P_ref
// (default 0). Momentum's linear part (momentum.h, which has its math).
#include "mot/tasks/velocity/momentum.h"

namespace mot::tasks::velocity {

class LinearMomentum : public Momentum {
 public:
  using Ptr = std::shared_ptr<LinearMomentum>;

  explicit LinearMomentum(model::ModelRef model, std::string name = "linear_momentum")
      : Momentum(model, Part::Linear, std::move(name)) {}
};

}  // namespace mot::tasks::velocity

#pragma once
// AngularMomentum: the robot's angular momentum about its CoM, L = A_G,ang v (kg m²/s, world-aligned), to
// b = L_ref (default 0: no angular momentum, the usual balance regulariser). Momentum's angular part
// (momentum.h, which has its math).
#include "mot/tasks/velocity/momentum.h"

namespace mot::tasks::velocity {

class AngularMomentum : public Momentum {
 public:
  using Ptr = std::shared_ptr<AngularMomentum>;

  explicit AngularMomentum(model::ModelRef model, std::string name = "angular_momentum")
      : Momentum(model, Part::Angular, std::move(name)) {}
};

}  // namespace mot::tasks::velocity

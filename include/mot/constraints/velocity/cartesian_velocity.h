#pragma once
// CartesianVelocity: bound on the twist of a link (relative to the world or to a base link).
//
//     −ξ_max ≤ J v ≤ ξ_max            6 rows [linear (m/s) ; angular (rad/s)], expressed in the base frame
//
// J = world-aligned Jacobian of the link origin, or the relative Jacobian in the base link's frame.
#include <string_view>

#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class CartesianVelocity : public Constraint {
 public:
  using Ptr = std::shared_ptr<CartesianVelocity>;

  /// ξ_max: [linear ×3 ; angular ×3], ≥ 0 (+∞ for none). `base_link` = "world" for the world.
  /// `name`: empty for the link's name.
  CartesianVelocity(model::ModelRef model, std::string_view link, const model::Vector6d& twist_max,
                    std::string_view base_link = "world", std::string name = "");
  void setLimits(const model::Vector6d& twist_max);

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  int link_ = -1, base_ = -1;
  model::Vector6d max_;
};

}  // namespace mot::constraints::velocity

#pragma once
// VelocityLimits: joint velocity bounds.
//
//     −s·v_max ≤ v ≤ s·v_max          (rad/s or m/s; 0 < s ≤ 1 a scale, v_max from the URDF by default)
//
// Floating-base coordinates are unbounded (the model's v_max is +∞ there).
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class VelocityLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<VelocityLimits>;

  explicit VelocityLimits(model::ModelRef model, double scale = 1.0, std::string name = "velocity_limits");
  /// Custom limits, size nv, ≥ 0 and not NaN (+∞ for none), or throws naming the coordinate.
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& v_max);
  const Eigen::VectorXd& limits() const { return v_max_; }

 protected:
  void computeConstraint() override;

 private:
  std::vector<std::string> v_names_;  // the model's, for the messages
  Eigen::VectorXd v_max_;
};

}  // namespace mot::constraints::velocity

#pragma once
// acceleration::VelocityLimits: joint velocity limits as bounds on q̈ for one control period.
//
//     −v_max ≤ v + q̈·dt ≤ v_max   ⇔   (−v_max − v)/dt ≤ q̈ ≤ (v_max − v)/dt          (rad/s², m/s²)
//
// v_max: the URDF's velocity limits times a scale (a joint without one is unbounded); v: the model's
// velocity (the measured one). A joint measured beyond its limit is brought back within one period (the
// interval stays non-empty). Floating-base coordinates are unbounded. Bounds on the block qddot.
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::acceleration {

class VelocityLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<VelocityLimits>;

  /// dt > 0 (s), 0 < scale ≤ 1. Throws std::invalid_argument otherwise.
  VelocityLimits(model::ModelRef model, double dt, double scale = 1.0, std::string name = "VelocityLimits");

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  double dt_;
  int first_;
  Eigen::VectorXd v_max_;
};

}  // namespace mot::constraints::acceleration

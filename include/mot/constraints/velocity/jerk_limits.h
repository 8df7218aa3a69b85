#pragma once
// JerkLimits: bounded joint jerk for velocity IK, one order above AccelerationLimits.
//
//     |(v − v_prev) − (v_prev − v_prev2)| ≤ j_max·dt²     (rad/s; j_max in rad/s³, dt in s)
//
// i.e. the acceleration (v − v_prev)/dt changes by at most j_max·dt per cycle. v_prev and v_prev2 are the x
// applied at the two previous cycles (after-solve hook; both start at zero). A scalar j_max applies to the
// joints, the floating base is free.
//
// Like AccelerationLimits it yields to the bound constraints it is built within (typically the
// AccelerationLimits, which itself yields to JointLimits and VelocityLimits): its box is clamped into
// theirs, so it is never contradictory; exceeded() counts the coordinates where it had to yield. Bounded
// jerk cannot always stop in time where only acceleration was planned for: the position limits win then.
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class JerkLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<JerkLimits>;

  JerkLimits(const model::ModelInterface& model, double dt, double j_max, std::vector<Constraint::Ptr> within = {},
             std::string name = "jerk_limits");
  /// Per velocity coordinate (size nv, > 0, +∞ = free).
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& j_max);
  const Eigen::VectorXd& limits() const { return j_max_; }

  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;
  const std::vector<Constraint::Ptr>& childConstraints() const override { return within_; }
  int exceeded() const { return exceeded_; }

 protected:
  void computeConstraint() override;

 private:
  double dt_;
  Eigen::VectorXd j_max_, previous_, previous2_;
  std::vector<Constraint::Ptr> within_;
  int exceeded_ = 0;
};

}  // namespace mot::constraints::velocity

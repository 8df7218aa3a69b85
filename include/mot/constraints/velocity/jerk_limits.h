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
#include "mot/constraints/velocity/box_within.h"

namespace mot::constraints::velocity {

class JerkLimits : public BoxWithin {
 public:
  using Ptr = std::shared_ptr<JerkLimits>;

  /// j_max > 0 on every joint (the floating base free; setLimits() per coordinate); `within` as
  /// AccelerationLimits'.
  JerkLimits(model::ModelRef model, double dt, double j_max, std::vector<Constraint::Ptr> within = {},
             std::string name = "jerk_limits");

  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;

 protected:
  void computeConstraint() override;

 private:
  Eigen::VectorXd previous_, previous2_, centre_;
};

}  // namespace mot::constraints::velocity

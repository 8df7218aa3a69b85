#pragma once
// AccelerationLimits: bounded joint acceleration for velocity IK.
//
//     v_prev − a_max·dt ≤ v ≤ v_prev + a_max·dt        (rad/s or m/s; a_max in rad/s² or m/s², dt in s)
//
// v_prev is the x applied at the previous cycle. It arrives through the after-solve hook
// (AutoStack::afterSolve, once per cycle) and starts at zero (setPreviousSolution() starts elsewhere, e.g.
// at a measured velocity). A scalar a_max applies to the joints; the floating base's six coordinates are
// then free (setLimits() bounds them too).
//
// Never contradictory, by construction: the constraint is built "within" other bound constraints (typically
// JointLimits with viability and VelocityLimits). They are updated first (they are its children), and its box
// is clamped into each of their intervals in turn:
//
//     lower = clamp(v_prev − a_max·dt, [l_c, u_c]),  upper = clamp(v_prev + a_max·dt, [l_c, u_c])
//
// So its interval always lies inside theirs and is never empty. When the box meets them, the interval is
// exactly box ∩ theirs. When it does not, the position and velocity bounds win and the interval is their
// point nearest to the box. A state is then not viable, e.g. a measured state, a joint pushed by contact or
// a limit changed at run time, and stopping safely takes more than a_max on that joint for that cycle.
// Along an integrated trajectory with JointLimits' viability at the same a_max this never happens (see
// joint_limits.h). exceeded() reports it. Adding the "within" constraints to the stack as well is harmless.
#include "mot/constraints/velocity/box_within.h"

namespace mot::constraints::velocity {

class AccelerationLimits : public BoxWithin {
 public:
  using Ptr = std::shared_ptr<AccelerationLimits>;

  /// a_max > 0 on every joint (the floating base free; setLimits() per coordinate). `within`: bound
  /// constraints of nv variables that this one yields to. Throws std::invalid_argument on dt ≤ 0, a_max ≤ 0,
  /// or a `within` of another size.
  AccelerationLimits(model::ModelRef model, double dt, double a_max,
                     std::vector<Constraint::Ptr> within = {}, std::string name = "acceleration_limits");

  void setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x);
  const Eigen::VectorXd& previousSolution() const { return previous_; }
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override { setPreviousSolution(x); }

 protected:
  void computeConstraint() override;

 private:
  Eigen::VectorXd previous_;
};

}  // namespace mot::constraints::velocity

#pragma once
// TorqueLimits (velocity level): joint velocities whose implied torques stay within the effort limits
// (the founding paper's TorqueLimits, its ref. [15]), from a one-period estimate of the inverse dynamics:
//
//     τ(v) = M(q) (v − v_prev)/dt + h(q, v_m) + D v − Σ_i J_iᵀ w_i    (N m or N, per actuated joint; D the
//                                                                      model's jointDamping())
//     −τ_max ≤ τ(v) ≤ τ_max   ⇔   −τ_max − c ≤ (M/dt + D) v ≤ τ_max − c,   c = h − M v_prev/dt − Σ J_iᵀ w_i
//
//  - v_prev: the v applied at the previous cycle (the after-solve hook; starts at 0, setPreviousSolution()
//    starts elsewhere); v_m: the model's velocity (set it: the measured one, or v_prev in a kinematic loop);
//    M(q), h(q, v_m) = C v + g: the model's (mot/model/model_interface.h).
//  - w_i: the wrenches the environment exerts on the links given at construction (world axes, [f ; τ]
//    about each link's origin, N and N m; setExternalWrench each cycle; 0 until set), J_i their
//    world-aligned Jacobians.
//  - τ_max: the URDF effort limits (a joint without one is a named error unless setLimits() gives it),
//    times a scale.
//  - One row per actuated joint (nu rows of A = M/dt); a floating base's six rows are the unactuated
//    dynamics, which velocity IK cannot enforce and which are not constrained here. On a floating base the
//    joint torques depend on the contact wrenches: without them (all w_i = 0) the estimate is that of a
//    robot in the air, so a standing robot's legs must give their contacts (mot sim feeds the simulator's
//    contact wrenches for the links that are sim.contacts). Fixed-base arms need none.
//  - The estimate is the rigid-body torque of the motion v commands, if the robot realises the period's
//    acceleration (v − v_prev)/dt. Measured on Panda in mot sim (tests/sim/torque_limits_test.cpp): with the
//    servos following the IK's reference, the simulated motion's own torque stays within 0.05 % of the
//    limits; the position servos' reported forces sit up to 11 % above it (MuJoCo's implicit servo), and
//    from the measured state (re-planning from positions that lag by the servos' deflection) the motion
//    needs up to 9 % more. Leave that margin on a position-servoed robot.
// Rows can contradict others (gravity alone beyond τ_max, a JointLimits brake needing more torque): the
// solver then says Infeasible and the loop applies its safe fallback. No allocation in update().
#include <string>
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class TorqueLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<TorqueLimits>;

  /// dt > 0 (s); scale > 0 multiplies the limits; `wrench_links`: links whose external wrench is given
  /// each cycle. Throws std::invalid_argument naming the culprit (dt, scale, an unknown link, a joint
  /// without an effort limit: give them with setLimits()).
  TorqueLimits(model::ModelRef model, double dt, double scale = 1.0,
               std::vector<std::string> wrench_links = {}, std::string name = "torque_limits",
               bool require_urdf_limits = true);

  /// τ_max per velocity coordinate (size nv, > 0, +∞ = free; the floating base's entries are ignored),
  /// before the scale.
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& limits);
  /// τ_max·scale (size nv).
  const Eigen::VectorXd& limits() const { return limits_; }
  double scale() const { return scale_; }
  double dt() const { return dt_; }

  void setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x);
  const Eigen::VectorXd& previousSolution() const { return previous_; }
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override { setPreviousSolution(x); }

  /// The links given as `wrench_links`.
  const std::vector<std::string>& externalWrenchLinks() const override { return wrench_names_; }
  /// The wrench on wrench link i this cycle (world axes, about the link's origin). Finite, or throws.
  void setExternalWrench(int i, const model::Vector6d& wrench) override;

  /// τ(v) (size nv; the floating base's entries 0) at the last update (kept up to date while inactive, so
  /// that a run without the constraint still measures its torques). No allocation.
  void torque(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> tau) const;
  /// max_i |τ_i(v)| / τ_max,i over the limited joints (1 = at a limit). No allocation.
  double load(const Eigen::Ref<const Eigen::VectorXd>& v) const;
  /// Introspection (Constraint): logs its load at the applied v.
  std::vector<std::string> signalNames() const override { return {"load"}; }
  void signals(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = load(v);
  }

 protected:
  void computeConstraint() override;
  void whileInactive() override { estimate(); }

 private:
  void estimate();  // M_, c_ at the model's state

  const model::ModelInterface& model_;
  double dt_, scale_;
  int first_ = 0;  // first actuated coordinate (6 on a floating base)
  Eigen::VectorXd limits_, previous_, c_, h_;
  mutable Eigen::VectorXd tau_scratch_;
  Eigen::MatrixXd M_, J_;
  std::vector<std::string> wrench_names_;
  std::vector<int> wrench_links_;
  std::vector<model::Vector6d> wrenches_;
};

}  // namespace mot::constraints::velocity

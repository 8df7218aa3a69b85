#pragma once
// JointLimits: joint position limits as velocity bounds for one control period.
//
//     γ (q_min − q)/dt ≤ v ≤ γ (q_max − q)/dt        (rad/s or m/s; dt in s; 0 < γ ≤ 1)
//
// from q(t+dt) = q + v·dt staying in [q_min, q_max]; γ < 1 approaches a limit geometrically instead of in
// one step. Floating-base coordinates are unbounded. Joints are 1-DoF (URDF revolute/prismatic): velocity
// coordinate i ≥ 6 (floating) or ≥ 0 (fixed base) maps to q coordinate i + (nq − nv). If q is already
// outside its limits, the bounds push it back (the interval stays non-empty).
//
// Viability (setAccelerationLimits, a_max > 0 per coordinate): the joint must also be able to stop before
// its limit when it brakes at a_max from the next cycle on (OpenSoT's JointLimitsInvariance, Del Prete 2018):
//
//     v·dt + v²/(2 a_max) ≤ q_max − q   ⇔   v ≤ −a_max·dt + sqrt((a_max·dt)² + 2 a_max (q_max − q))
//
// and symmetrically at q_min. v²/(2a) bounds the discrete braking distance (v − a·dt)dt + (v − 2a·dt)dt + …
// from above, so the bound is conservative. Why it matters: a state reached with a viable v always keeps a
// viable successor inside the acceleration box, the braking step v − a_max·dt (its braking distance shrinks
// by exactly the step taken, minus a·dt²/2), so these bounds and AccelerationLimits with the same a_max never
// contradict each other along an integrated trajectory. A joint found past a limit (a measured state:
// servo overshoot, sensor noise) is pushed back at most at a_max·dt per cycle, not within one cycle,
// so that the recovery itself does not kick it.
//
// What q is (setBoundCommand): the model's configuration (default), or the COMMAND, i.e. the positions
// integrated from the applied solutions (after-solve hook: q_cmd ← q_cmd + v·dt, starting at the model's
// configuration at the first update). Bound the command when the model's q is measured and servos track
// the command (mot sim, a position-controlled robot): the servo lag then cannot let the command run past
// a limit, and the bounds stay viable for the motion actually commanded. In a kinematic loop (mot run)
// both are the same q. The command re-synchronises with the model's configuration when any joint of the
// two differs by more than 0.1 rad (kResyncDistance): the servos are then not tracking this command
// (a new run started elsewhere, the robot was moved), and bounding a phantom would be wrong.
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class JointLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<JointLimits>;
  static constexpr double kResyncDistance = 0.1;

  /// Limits from the model (URDF). Throws std::invalid_argument unless dt > 0 and 0 < gain ≤ 1.
  JointLimits(model::ModelRef model, double dt, double gain = 1.0, std::string name = "joint_limits");
  /// Custom limits (size nq, q_min ≤ q_max, not NaN, ±∞ for none; the floating base's entries ignored):
  /// otherwise throws std::invalid_argument naming the coordinate (mot/constraints/limit_checks.h).
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& q_min, const Eigen::Ref<const Eigen::VectorXd>& q_max);
  void setGain(double gain);
  void setDt(double dt);
  /// Viability bounds (see above): a_max per velocity coordinate (size nv, > 0, +∞ = none; the floating
  /// base's entries are ignored), rad/s² or m/s². Default: none.
  void setAccelerationLimits(const Eigen::Ref<const Eigen::VectorXd>& a_max);
  /// The same a_max (> 0) for every joint.
  void setAccelerationLimits(double a_max);
  const Eigen::VectorXd& accelerationLimits() const { return a_max_; }
  /// Bound the integrated command instead of the model's configuration (see above). Re-synchronises the
  /// command with the model at the next update.
  void setBoundCommand(bool on);
  bool boundsCommand() const { return bound_command_; }
  /// The command (size nq; the model's q until the first update).
  const Eigen::VectorXd& command() const { return q_cmd_; }
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  double dt_, gain_;
  Eigen::VectorXd q_min_, q_max_;
  Eigen::VectorXd a_max_;  // nv, +∞ where no viability bound
  bool bound_command_ = false, command_synced_ = false;
  Eigen::VectorXd q_cmd_;  // nq
};

}  // namespace mot::constraints::velocity

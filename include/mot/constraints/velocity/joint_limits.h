#pragma once
// JointLimits: joint position limits as velocity bounds for one control period.
//
//     γ (q_min − q)/dt ≤ v ≤ γ (q_max − q)/dt        (rad/s or m/s; dt in s; 0 < γ ≤ 1)
//
// from q(t+dt) = q + v·dt staying in [q_min, q_max]; γ < 1 approaches a limit geometrically instead of in
// one step. Floating-base coordinates are unbounded. Joints are 1-DoF (URDF revolute/prismatic): velocity
// coordinate i ≥ 6 (floating) or ≥ 0 (fixed base) maps to q coordinate i + (nq − nv). If q is already
// outside its limits, the bounds push it back (the interval stays non-empty).
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class JointLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<JointLimits>;

  /// Limits from the model (URDF). Throws std::invalid_argument unless dt > 0 and 0 < gain ≤ 1.
  JointLimits(const model::ModelInterface& model, double dt, double gain = 1.0, std::string name = "joint_limits");
  /// Custom limits (size nq; entries of the floating base ignored).
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& q_min, const Eigen::Ref<const Eigen::VectorXd>& q_max);
  void setGain(double gain);
  void setDt(double dt);

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  double dt_, gain_;
  Eigen::VectorXd q_min_, q_max_;
};

}  // namespace mot::constraints::velocity

#pragma once
// JointAdmittance: a Postural task (postural.h) whose reference yields to the external joint torques: the
// joint-space Admittance task of the founding paper (OpenSoT's JointAdmittance), with a stiffness.
//
//     τ_e = h(q, v) − τ_m               Measurement::JointTorque (default): τ_m the joint torque sensors'
//                                       reading (what the motors exert), h = C(q, v) v + g(q) the model's
//     τ_e = the input                   Measurement::ExternalTorque: an external-torque estimate given directly
//     τ_f ← τ_f + α (τ_e − τ_f)         α = 1 − exp(−2π f_c dt): first-order low-pass, cut-off f_c (Hz)
//     δ_i ← (δ_i + dt c_i (τ_f,i − τ_ref,i)) / (1 + dt c_i k_i)      per joint, implicit Euler
//     then Postural on the reference q_ref ⊕ δ, feed-forward v_ref + δ̇
//
//  - τ in N m (N for prismatic joints); c_i the compliance, rad/(N m s) (≥ 0; 0: a plain posture row);
//    k_i the stiffness, N m/rad (≥ 0): with k = 0 the joint drifts at c·Δτ while the torque acts, with k > 0
//    it settles at δ = Δτ / k and comes back when the torque is released.
//  - The JointTorque estimate is quasi-static: the motion's own M q̈ is not known at the velocity level, so
//    it reads as an external torque −M q̈. Closed around the robot, each joint then behaves as a
//    mass-spring-damper c M q̈ + q̇ + c k q = c τ_ext: keep c small enough for c²·k·M < 1/4 (overdamped; Panda's
//    shoulder, M ≈ 2.5 kg m²: c = 0.02 with k = 200 is, c = 0.1 with k = 40 rings).
//  - A floating base's six coordinates have no compliance (their δ is 0).
//  - update() is pure: it computes this cycle's δ from the committed state (two updates equal one). The
//    after-solve hook commits it (τ_f, δ), so the admittance advances by dt once per control cycle, when
//    AutoStack::step (or AutoStack::afterSolve) ends the cycle.
// No allocation in update().
#include "mot/tasks/velocity/postural.h"

namespace mot::tasks::velocity {

class JointAdmittance : public Postural {
 public:
  using Ptr = std::shared_ptr<JointAdmittance>;
  enum class Measurement { JointTorque, ExternalTorque };

  /// dt: the control period (s, > 0).
  JointAdmittance(model::ModelRef model, double dt, std::string name = "joint_admittance",
                  Coordinates coordinates = Coordinates::All, Measurement measurement = Measurement::JointTorque);

  /// Compliance per velocity coordinate (size nv, ≥ 0, finite; the floating base's entries must be 0),
  /// rad/(N m s). Default 0.
  void setCompliance(const Eigen::Ref<const Eigen::VectorXd>& compliance);
  const Eigen::VectorXd& compliance() const { return c_joint_; }
  /// Stiffness per velocity coordinate (size nv, ≥ 0, finite), N m/rad. Default 0.
  void setStiffness(const Eigen::Ref<const Eigen::VectorXd>& stiffness);
  const Eigen::VectorXd& stiffness() const { return k_joint_; }
  /// Cut-off frequency of the torque filter, Hz (> 0; +∞: no filter). Default 10 Hz.
  void setCutoffFrequency(double hz);
  double cutoffFrequency() const { return cutoff_; }
  /// The external torque the task yields to none of (size nv). Default 0.
  void setTorqueReference(const Eigen::Ref<const Eigen::VectorXd>& tau_ref);
  Measurement measurement() const { return measurement_; }

  /// This cycle's reading (size nv, finite; the floating base's entries are ignored): τ_m, or τ_e.
  void setMeasuredTorque(const Eigen::Ref<const Eigen::VectorXd>& tau);
  const Eigen::VectorXd& measuredTorque() const { return tau_meas_; }
  /// Commits the last update's τ_f and δ: the admittance's one state advance per cycle.
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;
  /// The filtered external torque τ_f at the last update.
  const Eigen::VectorXd& externalTorque() const { return tau_filtered_; }
  /// δ at the last update (size nv).
  const Eigen::VectorXd& displacement() const { return delta_; }
  /// δ = 0 and the filter's state 0.
  void resetAdmittance();
  double dt() const { return dt_; }

  // Introspection (Task): it reads the joint torques or the external-torque estimate (measurement(); setSensed
  // = setMeasuredTorque) and logs how far it has yielded (displacement: ‖δ‖).
  Sensor sensor() const override {
    return {measurement_ == Measurement::ExternalTorque ? Sensor::Kind::ExternalJointTorque : Sensor::Kind::JointTorque, -1, {}};
  }
  void setSensed(const Eigen::Ref<const Eigen::VectorXd>& tau) override { setMeasuredTorque(tau); }
  std::vector<std::string> signalNames() const override { return {"displacement"}; }
  void signals(Eigen::Ref<Eigen::VectorXd> out) const override { out[0] = delta_.norm(); }

 protected:
  void computeAB() override;

 private:
  void checkSize(const Eigen::Ref<const Eigen::VectorXd>& x, const char* what) const;

  double dt_, cutoff_ = 10.0, alpha_ = 1.0;
  Measurement measurement_;
  int first_ = 0;  // first joint coordinate (6 on a floating base)
  Eigen::VectorXd c_joint_, k_joint_, tau_ref_, tau_meas_, tau_filtered_, h_, delta_, rate_;
  Eigen::VectorXd committed_tau_filtered_, committed_delta_;  // the state at the end of the last cycle
};

}  // namespace mot::tasks::velocity

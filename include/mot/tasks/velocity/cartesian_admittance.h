#pragma once
// CartesianAdmittance: a Cartesian task (cartesian.h) whose reference yields to the wrench a force-torque
// sensor measures: the founding paper's Admittance task (OpenSoT's CartesianAdmittance), with a stiffness.
//
//     w_f ← w_f + α (w_s − w_f)           α = 1 − exp(−2π f_c dt): first-order low-pass, cut-off f_c (Hz)
//     Δw  = X w_f − w_ref                 X: the filtered sensor wrench moved to the task's point, base axes
//     δ̇   = C (Δw − K δ)                  δ = [δp ; δθ]: the reference's displacement from the anchor pose
//     δ  ← (I + dt C K)⁻¹ (δ + dt C Δw)   implicit Euler: stable for any stiffness and period
//     then the Cartesian task on the reference  p_ref + δp,  exp(δθ) R_ref,  feed-forward ξ_ref + δ̇
//
//  - w_s = [f ; τ] (N, N m): the wrench the sensor's side of the robot (the sensor link and what hangs from
//    it: the hand, the tool, the environment touching them) exerts on the rest, in the sensor's frame at
//    its origin. A constant force F pushing on the hand reads w_s = [R_sᵀ F ; …]. The weight of a tool
//    beyond the sensor is in w_s too: put it in w_ref (or calibrate it out before).
//  - C: compliance per axis (diagonal), m/(N s) and rad/(N m s), ≥ 0; an axis with C = 0 is a plain
//    Cartesian row. K: stiffness per axis, N/m and N m/rad, ≥ 0. With K = 0 the reference moves at C·Δw
//    while the force acts and stays where it went; with K > 0 it settles at δ = Δw / K (per axis) and comes
//    back to the anchor when the force is released, with the time constant 1/(C K).
//  - Axes of C, K, Δw, w_ref and δ: the task's base frame (the world by default); in body-frame mode the
//    distal link's axes (C_base = R diag(C) Rᵀ at the current orientation R).
//  - setReference() (Cartesian's) sets the anchor: the pose δ is measured from.
//  - update() is pure: it computes this cycle's δ from the committed state (two updates equal one). The
//    after-solve hook commits it (w_f, δ), so the admittance advances by dt once per control cycle, when
//    AutoStack::step (or AutoStack::afterSolve) ends the cycle.
//  - The sensor must be one of the model's force-torque sensors (ModelInterface::forceTorqueSensors(), the
//    SRDF group `force_torque_sensors`) when the model has any; otherwise any link. It should carry the
//    distal link's side: the wrench is moved to the task's point as a rigid-body wrench.
// No allocation in update().
#include <string_view>

#include "mot/tasks/velocity/cartesian.h"

namespace mot::tasks::velocity {

class CartesianAdmittance : public Cartesian {
 public:
  using Ptr = std::shared_ptr<CartesianAdmittance>;

  /// dt: the control period (s, > 0). Unknown links throw std::invalid_argument with suggestions.
  CartesianAdmittance(model::ModelRef model, std::string_view distal_link, std::string_view sensor_link, double dt,
                      std::string_view base_link = "world", std::string name = "");

  /// C per axis (≥ 0, finite), m/(N s) and rad/(N m s). Default 0: a plain Cartesian task.
  void setCompliance(const model::Vector6d& compliance);
  const model::Vector6d& compliance() const { return C_; }
  /// K per axis (≥ 0, finite), N/m and N m/rad. Default 0.
  void setStiffness(const model::Vector6d& stiffness);
  const model::Vector6d& stiffness() const { return K_; }
  /// Cut-off frequency of the wrench filter, Hz (> 0; +∞: no filter). Default 10 Hz.
  void setCutoffFrequency(double hz);
  double cutoffFrequency() const { return cutoff_; }
  /// The wrench the task yields to none of (task axes, at the task's point). Default 0.
  void setWrenchReference(const model::Vector6d& w_ref);
  const model::Vector6d& wrenchReference() const { return w_ref_; }

  /// The sensor's reading this cycle (sensor frame, at its origin; see above). Finite, or throws.
  void setMeasuredWrench(const model::Vector6d& w_sensor);
  const model::Vector6d& measuredWrench() const { return w_meas_; }
  /// The filtered wrench at the task's point, in the task's axes, at the last update (before − w_ref).
  const model::Vector6d& taskWrench() const { return w_task_; }
  /// δ at the last update.
  const model::Vector6d& displacement() const { return delta_; }
  /// Commits the last update's w_f and δ: the admittance's one state advance per cycle.
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;
  /// δ = 0 and the filter's state 0 (as at construction).
  void resetAdmittance();

  int sensorLink() const { return sensor_; }
  const std::string& sensorName() const { return sensor_name_; }
  double dt() const { return dt_; }

  // Introspection (Task): it reads the force-torque sensor at sensorLink() (setSensed = setMeasuredWrench)
  // and logs the wrench it yields to (taskWrench(): wrench_fx … wrench_tz).
  Sensor sensor() const override { return {Sensor::Kind::ForceTorque, sensor_, sensor_name_}; }
  void setSensed(const Eigen::Ref<const Eigen::VectorXd>& wrench) override;
  std::vector<std::string> signalNames() const override;
  void signals(Eigen::Ref<Eigen::VectorXd> out) const override { out = w_task_; }

 protected:
  void computeAB() override;

 private:
  int sensor_ = -1;
  std::string sensor_name_;
  double dt_, cutoff_ = 10.0, alpha_ = 1.0;
  model::Vector6d C_ = model::Vector6d::Zero(), K_ = model::Vector6d::Zero(), w_ref_ = model::Vector6d::Zero();
  model::Vector6d w_meas_ = model::Vector6d::Zero(), w_filtered_ = model::Vector6d::Zero();
  model::Vector6d w_task_ = model::Vector6d::Zero(), delta_ = model::Vector6d::Zero();
  // The state at the end of the last cycle (what update() starts from).
  model::Vector6d committed_w_filtered_ = model::Vector6d::Zero(), committed_delta_ = model::Vector6d::Zero();
};

}  // namespace mot::tasks::velocity

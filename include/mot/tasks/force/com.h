#pragma once
// force::CoM: the centroidal dynamics the contact wrenches must realise (x = the stacked contact wrenches of
// mot/force/contacts.h, world frame).
//
//     m (c̈_d − g) = Σ_i f_i                               (N)
//     k̇_d        = Σ_i (p_i − c) × f_i + τ_i              (N m; τ_i only for surface contacts)
//
//     A = [ I_3 … I_3 (f_i columns)      0 (τ_i) ]        b = [ m (c̈_d − g) ]
//         [ [p_i − c]× (f_i columns)   I_3 (τ_i) ]            [ k̇_d         ]
//
// c: CoM (m, world), p_i: origin of contact link i, g: the model's gravity, k̇_d: the desired rate of the
// angular momentum about the CoM. The desired CoM acceleration (m/s²) is
//
//     c̈_d = c̈_ref + K_p (c_ref − c) + K_d (ċ_ref − ċ)        (K_p in 1/s², K_d in 1/s; both 0 by default)
//
// so that by default (references 0) the task asks the contacts to compensate gravity exactly.
#include "mot/common/checks.h"
#include "mot/force/contacts.h"
#include "mot/tasks/task.h"

namespace mot::tasks::force {

class CoM : public Task {
 public:
  using Ptr = std::shared_ptr<CoM>;

  explicit CoM(mot::force::ContactsRef contacts, std::string name = "force_com");

  /// c̈_ref (m/s², world).
  void setAccelerationReference(const Eigen::Vector3d& acceleration) {
    requireFinite(acceleration, "force::CoM", name(), "the acceleration reference");
    acceleration_ref_ = acceleration;
  }
  /// c_ref (m) and ċ_ref (m/s) tracked with the gains below.
  void setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  /// K_p (1/s²), K_d (1/s), both ≥ 0.
  void setGains(double kp, double kd);
  /// k̇_d (N m, world).
  void setAngularMomentumRateReference(const Eigen::Vector3d& rate) {
    requireFinite(rate, "force::CoM", name(), "the angular momentum rate reference");
    angular_rate_ref_ = rate;
  }
  /// The desired CoM acceleration of the last update.
  const Eigen::Vector3d& desiredAcceleration() const { return acceleration_d_; }

 protected:
  void computeAB() override;

 private:
  const mot::force::Contacts& contacts_;
  Eigen::Vector3d acceleration_ref_ = Eigen::Vector3d::Zero(), angular_rate_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_ref_ = Eigen::Vector3d::Zero(), velocity_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_d_ = Eigen::Vector3d::Zero();
  double kp_ = 0, kd_ = 0;
};

}  // namespace mot::tasks::force

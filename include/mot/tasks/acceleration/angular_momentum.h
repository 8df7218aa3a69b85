#pragma once
// acceleration::AngularMomentum: the rate of the robot's angular momentum about its CoM (centroidal).
//
//     A = A_G,ang                                   3 x nv, the angular rows of the centroidal momentum matrix
//     b = L̇_ref + K_d (L_ref − A_G,ang v) − Ȧ_G,ang v      N m (kg m²/s²), world-aligned
//
// L = A_G,ang v (kg m²/s), so L̇ = A_G,ang q̈ + Ȧ_G,ang v. The task drives L to L_ref (default 0, the balance
// regulariser) with the gain K_d (1/s, default 10; K_p is not used: L has no position). Ȧ_G,ang v is the
// central difference (A_G(q ⊕ εv) − A_G(q ⊖ εv)) v / 2ε on a private copy of the model (ModelInterface::
// clone), so the model the stack reads is never touched; it costs two kinematic updates of that copy
// per cycle. No allocation in update().
#include <memory>

#include "mot/tasks/acceleration/acceleration_task.h"

namespace mot::tasks::acceleration {

class AngularMomentum : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<AngularMomentum>;

  explicit AngularMomentum(model::ModelRef model, std::string name = "angular_momentum");

  /// L_ref (kg m²/s) and its rate (N m), world-aligned.
  void setReference(const Eigen::Vector3d& L_ref, const Eigen::Vector3d& L_rate = Eigen::Vector3d::Zero());
  /// Ȧ_G,ang v at the last update (N m).
  const Eigen::Vector3d& bias() const { return bias_; }

 protected:
  void computeAB() override;

 private:
  std::shared_ptr<model::ModelInterface> workspace_;
  Eigen::MatrixXd A_G_;  // 6 x nv
  Eigen::VectorXd q_;    // nq
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero(), rate_ = Eigen::Vector3d::Zero(), bias_ = Eigen::Vector3d::Zero();
};

}  // namespace mot::tasks::acceleration

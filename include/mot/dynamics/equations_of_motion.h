#pragma once
// EquationsOfMotion: the rigid-body dynamics, assembled once for everything that reads them
// (acceleration::DynamicFeasibility its six base rows, acceleration::TorqueLimits its actuated rows,
// InverseDynamics the torques):
//
//     M(q) q̈ + bias(q, v) − Jcᵀ w = Sᵀ τ          bias = h + D v          Jcᵀ = [J_1ᵀ … J_kᵀ]
//
// M, h: the model's (mot/model/model_interface.h); D = jointDamping(), the joints' viscous damping the motors
// supply; J_i: the world-aligned Jacobian at contact i's link origin, its wrench rows (3 for a point contact,
// 6 for a surface), so that J_iᵀ w_i is the generalized force of w_i = [f ; τ] (world axes, at the link's
// origin; mot/force/contacts.h). A workspace: sized at construction; update() reads the model's current
// state and allocates nothing.
#include <Eigen/Core>

#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"

namespace mot::dynamics {

class EquationsOfMotion {
 public:
  /// `contacts`: null for none, else built on `model`. Both must outlive this: its owner keeps them alive.
  EquationsOfMotion(const model::ModelInterface& model, const force::Contacts* contacts);

  /// M, bias and Jcᵀ at the model's current q, v (update the model first). No allocation.
  void update();

  /// M(q), nv x nv.
  const Eigen::MatrixXd& M() const { return M_; }
  /// h + D v, size nv: the generalized forces the motion needs at q̈ = 0 and no wrench.
  const Eigen::VectorXd& bias() const { return bias_; }
  /// Jcᵀ, nv x contacts.n() (column blocks at the contacts' offsets); no columns without contacts.
  const Eigen::MatrixXd& contactJacobianT() const { return JcT_; }

 private:
  const model::ModelInterface& model_;
  const force::Contacts* contacts_;
  Eigen::MatrixXd M_, J_, JcT_;  // nv x nv, 6 x nv, nv x nw
  Eigen::VectorXd bias_;
};

}  // namespace mot::dynamics

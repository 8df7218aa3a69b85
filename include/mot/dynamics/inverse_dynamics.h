#pragma once
// InverseDynamics: the joint torques that realise an acceleration-level solution x = [q̈ ; w_1 ; … ; w_k],
// from the equations of motion
//
//     M(q) q̈ + h(q, v) + D v = Sᵀ τ + Σ_i J_iᵀ w_i          τ = S (M q̈ + h + D v − Σ_i J_iᵀ w_i)   (N m or N)
//
// (mot/model/model_interface.h for M, h, the joint damping D = jointDamping() and v's convention: the URDF's
// <dynamics damping> is what its joints dissipate, so the motors supply it; Coulomb friction is not
// compensated. mot/force/contacts.h for the wrenches: world
// axes, at each contact link's origin, J_i its world-aligned Jacobian there). On a floating base the first
// six rows of M q̈ + h − Σ J_iᵀ w_i are what no motor can produce: baseResidual(), zero (to rounding) when x
// satisfies acceleration::DynamicFeasibility. A workspace: sized at construction, compute() allocates
// nothing. The model must be updated at the state of the solve.
#include <Eigen/Core>
#include <memory>

#include "mot/dynamics/equations_of_motion.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"

namespace mot::dynamics {

class InverseDynamics {
 public:
  /// No contacts: a fixed-base arm, or a robot in the air.
  explicit InverseDynamics(model::ModelRef model);
  /// The contacts must be built on `model` (checked).
  InverseDynamics(model::ModelRef model, force::ContactsRef contacts);

  /// q̈ (size nv) and the stacked wrenches (size contacts.n(), empty without contacts). Throws
  /// std::invalid_argument on wrong sizes. No allocation.
  void compute(const Eigen::Ref<const Eigen::VectorXd>& qddot, const Eigen::Ref<const Eigen::VectorXd>& wrenches);

  /// M q̈ + h − Σ J_iᵀ w_i (size nv): the generalized forces the joints must supply.
  const Eigen::VectorXd& generalizedForces() const { return tau_full_; }
  /// The actuated joints' torques, S·generalizedForces() (size nu).
  auto torques() const { return tau_full_.tail(nu_); }
  /// The floating base's six rows of generalizedForces() (size 6; empty on a fixed base).
  auto baseResidual() const { return tau_full_.head(model_->nv() - nu_); }
  /// ‖baseResidual‖∞ / max(1, ‖M q̈‖∞, ‖h + D v‖∞, ‖Σ J_iᵀ w_i‖∞): how far x is from the dynamics, relative to the
  /// size of its terms (0 on a fixed base).
  double relativeBaseResidual() const;

 private:
  struct Checked {};  // the contacts (null for none) are known to be built on the model
  InverseDynamics(model::ModelRef model, std::shared_ptr<const force::Contacts> contacts, Checked);

  model::ModelRef model_;                           // shares the model's ownership
  std::shared_ptr<const force::Contacts> contacts_;  // null for none; shares their ownership
  int nu_ = 0;
  EquationsOfMotion eom_;
  Eigen::VectorXd Mqdd_, jtw_, tau_full_;
};

}  // namespace mot::dynamics

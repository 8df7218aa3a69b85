#pragma once
// acceleration::TorqueLimits: the actuated joints' torques of an inverse-dynamics solution within their
// effort limits,
//
//     τ = S (M q̈ + h − Σ_i J_iᵀ w_i)                       (N m or N, the nu actuated rows; S selects them)
//     −τ_max ≤ τ ≤ τ_max   ⇔   −τ_max − S h ≤ [ S M   −S J_1ᵀ … ] x ≤ τ_max − S h
//
// x: blocks qddot (nv) and, with contacts, wrench:<link> (mot/force/contacts.h: world axes, at the link
// origin; J_i the world-aligned Jacobian at that origin). τ_max: the URDF effort limits times a scale; a
// joint without one is a named error unless setLimits() gives it. One row per actuated joint, named
// "TorqueLimits[<joint>]". Rows may contradict others (gravity alone beyond τ_max): the solver then says
// Infeasible. No allocation in update().
#include "mot/constraints/constraint.h"
#include "mot/dynamics/equations_of_motion.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::acceleration {

class TorqueLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<TorqueLimits>;

  /// Without contacts (a fixed-base arm, a robot in the air): x = qddot.
  explicit TorqueLimits(model::ModelRef model, double scale = 1.0, std::string name = "TorqueLimits");
  /// With contact wrenches: x = [qddot ; the contacts' wrenches]. The contacts must be built on `model`.
  TorqueLimits(model::ModelRef model, force::ContactsRef contacts, double scale = 1.0,
               std::string name = "TorqueLimits");
  /// With the limits given (size nv, as setLimits), for a model whose URDF has none. `contacts` may be null.
  TorqueLimits(model::ModelRef model, std::shared_ptr<const force::Contacts> contacts,
               const Eigen::Ref<const Eigen::VectorXd>& tau_max, std::string name = "TorqueLimits");

  /// τ_max per velocity coordinate (size nv; the floating base's six entries ignored), > 0 on every
  /// actuated joint (+∞ = free), then times the scale; as velocity::TorqueLimits::setLimits (limit_checks.h).
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& tau_max);
  /// The limits in use (size nv, floating base: 0).
  const Eigen::VectorXd& limits() const { return tau_max_; }
  /// Whether the model has a floating base (its six rows are not torques, DynamicFeasibility's business).
  bool floatingBase() const { return first_ > 0; }
  /// On a fixed base every row is a joint's torque: bounding them ties q̈ and the wrenches (Constraint).
  bool tiesDynamics() const override { return !floatingBase(); }
  std::string rowName(int row) const override;

 protected:
  void computeConstraint() override;

 private:
  TorqueLimits(model::ModelRef model, std::shared_ptr<const force::Contacts> contacts, double scale, std::string name,
               bool from_urdf);

  const model::ModelInterface& model_;
  const force::Contacts* contacts_;
  int first_;  // first actuated velocity coordinate (6 on a floating base)
  double scale_;
  Eigen::VectorXd tau_max_;
  dynamics::EquationsOfMotion eom_;
};

}  // namespace mot::constraints::acceleration

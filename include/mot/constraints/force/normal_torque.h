#pragma once
// force::NormalTorque: the torque about the contact normal that a rectangular foot can transmit without
// slipping or tilting (the τ_z faces of the wrench cone of Caron, Pham, Nakamura, ICRA 2015,
// "Stability of surface contacts for humanoid robots: closed-form formulae of the contact wrench cone").
// Local wrench (f, τ) at the centre of a rectangle of half-sizes X, Y (m), friction μ:
//
//     τ_min ≤ τ_z ≤ τ_max
//     τ_min = −μ(X+Y) f_z + |Y f_x − μ τ_x| + |X f_y − μ τ_y|
//     τ_max = +μ(X+Y) f_z − |Y f_x + μ τ_x| − |X f_y + μ τ_y|
//
// each absolute value expanded into its two signs: 8 rows per contact, all ≤ 0. Use with FrictionCones
// (μ per axis) and CoP (|CoP| within X, Y) for the whole cone. Surface contacts only.
#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"

namespace mot::constraints::force {

class NormalTorque : public Constraint {
 public:
  using Ptr = std::shared_ptr<NormalTorque>;

  /// Half-sizes X, Y > 0 (m) and μ > 0, the same for every contact.
  NormalTorque(mot::force::ContactsRef contacts, double half_length_x, double half_length_y, double mu,
               std::string name = "normal_torque");

 protected:
  void computeConstraint() override;

 private:
  const mot::force::Contacts& contacts_;
  double X_, Y_, mu_;
};

}  // namespace mot::constraints::force

#pragma once
// acceleration::DynamicFeasibility: the floating base's rows of the equations of motion, the dynamics the
// motors cannot change (the unactuated part of M q̈ + h + D v = Sᵀ τ + Σ_i J_iᵀ w_i):
//
//     A = [ M_b   −J_1,bᵀ  …  −J_k,bᵀ ]          6 x (nv + Σ wrench sizes), blocks qddot, wrench:<link>…
//     b = −(h + D v)_b                           N, N m (the base's generalized forces, v's base coordinates)
//
// M_b, (h + D v)_b: the first six rows of M(q) and of the bias h(q, v) + D v (mot/dynamics/equations_of_motion.h,
// written once for this task, TorqueLimits and InverseDynamics; D: the model's damping, none on a
// URDF's floating base); J_i,b: the first six
// columns of contact i's world-aligned Jacobian at its link origin (its 3 linear rows for a point contact),
// so that J_iᵀ w_i is the generalized force of the wrench w_i = [f ; τ] (world axes, at the link origin:
// mot/force/contacts.h). As a constraint (`constraints::TaskToConstraint`) it makes x physically
// realisable; the torques then follow from the actuated rows (mot/dynamics/inverse_dynamics.h).
// A fixed base has no unactuated rows: the constructor throws (TorqueLimits bounds a fixed arm's torques).
#include "mot/dynamics/equations_of_motion.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::acceleration {

class DynamicFeasibility : public Task {
 public:
  using Ptr = std::shared_ptr<DynamicFeasibility>;

  /// The contacts must be built on `model` (checked).
  DynamicFeasibility(model::ModelRef model, force::ContactsRef contacts,
                     std::string name = "dynamics");
  /// The base coordinate of the row (the model's vNames(): "base_x" … "base_rz").
  std::string rowLabel(int row) const override;
  /// Its rows are the floating base's equations of motion (Task).
  bool tiesDynamics() const override { return true; }

 protected:
  void computeAB() override;

 private:
  const model::ModelInterface& model_;
  const force::Contacts& contacts_;
  dynamics::EquationsOfMotion eom_;
};

}  // namespace mot::tasks::acceleration

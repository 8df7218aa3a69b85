#pragma once
// Small helpers shared by the velocity tasks and constraints (internal header).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "mot/common/math.h"
#include "mot/model/model_interface.h"

namespace mot::tasks::velocity {

using mot::rotationExp;
using mot::rotationLog;
using mot::skew;

/// Central finite-difference gradient of a scalar function f() of the model's configuration, along each
/// velocity coordinate i ≥ `first` (∂f(q ⊕ ε e_i)/∂ε at 0); coordinates below `first` get 0.
/// MUTATES the model (sets q, updates) and restores it: q as it was, then model.update(), so the model reads
/// exactly as before the call. Buffers are the caller's (sized nq, nv, nq): no allocation.
template <class F>
void configurationGradient(model::ModelInterface& model, F&& f, double eps, int first, Eigen::VectorXd& q0,
                           Eigen::VectorXd& dv, Eigen::VectorXd& q_perturbed, Eigen::Ref<Eigen::VectorXd> gradient) {
  q0 = model.getJointPosition();
  dv.setZero();
  gradient.setZero();
  for (int i = first; i < model.nv(); ++i) {
    dv[i] = eps;
    model.integrate(q0, dv, 1.0, q_perturbed);
    model.setJointPosition(q_perturbed);
    model.update();
    const double fp = f();
    dv[i] = -eps;
    model.integrate(q0, dv, 1.0, q_perturbed);
    model.setJointPosition(q_perturbed);
    model.update();
    const double fm = f();
    dv[i] = 0.0;
    gradient[i] = (fp - fm) / (2.0 * eps);
  }
  model.setJointPosition(q0);
  model.update();
}

}  // namespace mot::tasks::velocity

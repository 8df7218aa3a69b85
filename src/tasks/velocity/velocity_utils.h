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

/// Central finite-difference gradient at q0 of a scalar function f() of `workspace`'s configuration, along
/// each velocity coordinate i ≥ `first` (∂f(q0 ⊕ ε e_i)/∂ε at 0); coordinates below `first` get 0.
/// `workspace` is the task's private copy of the model (ModelInterface::clone): it is set to the perturbed
/// configurations and updated, so that the model the stack reads is never touched. Buffers are the caller's
/// (sized nv, nq): no allocation.
template <class F>
void configurationGradient(model::ModelInterface& workspace, F&& f, double eps, int first, const Eigen::VectorXd& q0,
                           Eigen::VectorXd& dv, Eigen::VectorXd& q_perturbed, Eigen::Ref<Eigen::VectorXd> gradient) {
  model::ModelInterface& model = workspace;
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
}

}  // namespace mot::tasks::velocity

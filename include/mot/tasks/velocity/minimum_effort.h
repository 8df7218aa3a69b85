#pragma once
// MinimumEffort: move towards configurations where gravity costs less torque.
//
//     f(q) = Σ_i (g_i(q) / τmax_i)²     over actuated coordinates with a finite τmax_i > 0 (dimensionless)
//     A = I (nv x nv),  b = −λ ∇f(q)    (∇ along each velocity coordinate: ∂f(q ⊕ ε e_i)/∂ε, 1/rad)
//
// so that v = b is a gradient descent on f at rate λ (1/s). g(q) = ModelInterface::getGravity.
// The gradient is by central finite differences (step 1e-6 rad), 2·nu model updates per cycle; the
// floating-base entries of ∇f are 0 (the base is left to other tasks).
//
// The perturbed configurations are evaluated on a private copy of the model (ModelInterface::clone, made
// at construction, its configuration set from the model each update): the task reads the model, never
// writes it.
#include <memory>

#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class MinimumEffort : public Task {
 public:
  using Ptr = std::shared_ptr<MinimumEffort>;

  explicit MinimumEffort(model::ModelRef model, std::string name = "minimum_effort");

  /// f(q) at the model's current state (updates nothing).
  double effort() const { return effortOf(model_); }
  /// ∇f at the last update.
  const Eigen::VectorXd& gradient() const { return gradient_; }
  void setStep(double eps) { eps_ = eps; }

 protected:
  void computeAB() override;

 private:
  double effortOf(const model::ModelInterface& model) const;

  const model::ModelInterface& model_;
  std::shared_ptr<model::ModelInterface> workspace_;  // the finite differences' private copy
  double eps_ = 1e-6;
  Eigen::VectorXd inv_tau_max_;  // 1/τmax (0 where unbounded or not actuated)
  mutable Eigen::VectorXd g_;
  Eigen::VectorXd gradient_, dv_, qp_;
};

}  // namespace mot::tasks::velocity

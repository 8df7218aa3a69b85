#pragma once
// Manipulability: move away from singularities of a link's Jacobian (Yoshikawa's measure).
//
//     f(q) = √det(J Jᵀ)     J: 6 x nv Jacobian of the link (world-aligned, or relative to a base link)
//     A = I (nv x nv),  b = +λ ∇f(q)     (gradient ascent at rate λ, 1/s)
//
// ∇f by central finite differences along each velocity coordinate (step 1e-6), 2·nv model updates per
// cycle (with a base link, the floating-base entries are 0: they do not change the relative Jacobian).
//
// The perturbed configurations are evaluated on a private copy of the model (ModelInterface::clone, made
// at construction): the task reads the model, never writes it.
#include <memory>
#include <string_view>

#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Manipulability : public Task {
 public:
  using Ptr = std::shared_ptr<Manipulability>;

  /// `base_link` = "world" for the world-aligned Jacobian.
  /// `name`: empty for the link's name.
  Manipulability(model::ModelRef model, std::string_view link, std::string_view base_link = "world",
                 std::string name = "");

  /// f(q) at the model's current state.
  double manipulability() const { return manipulabilityOf(model_); }
  const Eigen::VectorXd& gradient() const { return gradient_; }
  void setStep(double eps) { eps_ = eps; }

 protected:
  void computeAB() override;

 private:
  double manipulabilityOf(const model::ModelInterface& model) const;

  const model::ModelInterface& model_;
  std::shared_ptr<model::ModelInterface> workspace_;  // the finite differences' private copy
  int link_ = -1, base_ = -1;
  double eps_ = 1e-6;
  mutable Eigen::MatrixXd J_;
  mutable Eigen::Matrix<double, 6, 6> JJt_;
  Eigen::VectorXd gradient_, dv_, qp_;
};

}  // namespace mot::tasks::velocity

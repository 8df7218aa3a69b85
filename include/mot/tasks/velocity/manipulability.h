#pragma once
// Manipulability: move away from singularities of a link's Jacobian (Yoshikawa's measure).
//
//     f(q) = √det(J Jᵀ)     J: 6 x nv Jacobian of the link (world-aligned, or relative to a base link)
//     A = I (nv x nv),  b = +λ ∇f(q)     (gradient ascent at rate λ, 1/s)
//
// ∇f by central finite differences along each velocity coordinate (step 1e-6), 2·nv model updates per
// cycle (with a base link, the floating-base entries are 0: they do not change the relative Jacobian).
//
// NOTE: like MinimumEffort, update() MUTATES the model (perturbs q, updates) and restores it (q as it was,
// then model.update()): it needs a non-const model and exclusive use of it during update().
#include <string_view>

#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Manipulability : public Task {
 public:
  using Ptr = std::shared_ptr<Manipulability>;

  /// `base_link` = "world" for the world-aligned Jacobian.
  Manipulability(std::string name, model::ModelInterface& model, std::string_view link,
                 std::string_view base_link = "world");

  /// f(q) at the model's current state.
  double manipulability() const;
  const Eigen::VectorXd& gradient() const { return gradient_; }
  void setStep(double eps) { eps_ = eps; }

 protected:
  void computeAB() override;

 private:
  model::ModelInterface& model_;
  int link_ = -1, base_ = -1;
  double eps_ = 1e-6;
  mutable Eigen::MatrixXd J_;
  mutable Eigen::Matrix<double, 6, 6> JJt_;
  Eigen::VectorXd gradient_, q0_, dv_, qp_;
};

}  // namespace mot::tasks::velocity

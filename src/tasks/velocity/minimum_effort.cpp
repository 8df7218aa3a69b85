#include "mot/tasks/velocity/minimum_effort.h"

#include <cmath>

#include "velocity_utils.h"

namespace mot::tasks::velocity {

MinimumEffort::MinimumEffort(model::ModelRef model, std::string name)
    : Task(std::move(name), model->nv(), model->nv()), model_(model), workspace_(model->clone()) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  A_.setIdentity();
  const int first = model->isFloatingBase() ? 6 : 0;
  inv_tau_max_.setZero(model->nv());
  for (int i = first; i < model->nv(); ++i) {
    const double t = model->effortMax()[i];
    if (std::isfinite(t) && t > 0) inv_tau_max_[i] = 1.0 / t;
  }
  g_.setZero(model->nv());
  gradient_.setZero(model->nv());
  qp_.setZero(model->nq());
  dv_.setZero(model->nv());
}

double MinimumEffort::effortOf(const model::ModelInterface& model) const {
  model.getGravity(g_);
  return g_.cwiseProduct(inv_tau_max_).squaredNorm();
}

void MinimumEffort::computeAB() {
  A_.setIdentity();
  configurationGradient(*workspace_, [this] { return effortOf(*workspace_); }, eps_, model_.isFloatingBase() ? 6 : 0,
                        model_.getJointPosition(), dv_, qp_, gradient_);
  b_ = -lambda_ * gradient_;
}

}  // namespace mot::tasks::velocity

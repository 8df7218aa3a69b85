#include "mot/tasks/acceleration/angular_momentum.h"

#include "mot/common/checks.h"

#include <cmath>

namespace mot::tasks::acceleration {

AngularMomentum::AngularMomentum(model::ModelRef model, std::string name)
    : AccelerationTask(std::move(name), 3, model, 0.0), workspace_(model->clone()) {
  setGains(0.0, 10.0);
  A_G_.setZero(6, model->nv());
  q_.setZero(model->nq());
}

void AngularMomentum::setReference(const Eigen::Vector3d& L_ref, const Eigen::Vector3d& L_rate) {
  requireFinite(L_ref, "acceleration::AngularMomentum", name(), "the reference");
  requireFinite(L_rate, "acceleration::AngularMomentum", name(), "the rate reference");
  reference_ = L_ref;
  rate_ = L_rate;
}

void AngularMomentum::computeAB() {
  const auto& q = model_.getJointPosition();
  const auto& v = model_.getJointVelocity();
  model_.getCentroidalMomentumMatrix(A_G_);
  A_ = A_G_.bottomRows<3>();
  // Ȧ v along the motion: a step ε‖v‖ of 1e-6 rad keeps the difference's truncation and rounding both small.
  const double speed = v.lpNorm<Eigen::Infinity>();
  bias_.setZero();
  if (speed > 0) {
    const double eps = 1e-6 / speed;
    Eigen::Vector3d plus, minus;
    model_.integrate(q, v, eps, q_);
    workspace_->setJointPosition(q_);
    workspace_->update();
    workspace_->getCentroidalMomentumMatrix(A_G_);
    plus.noalias() = A_G_.bottomRows<3>() * v;
    model_.integrate(q, v, -eps, q_);
    workspace_->setJointPosition(q_);
    workspace_->update();
    workspace_->getCentroidalMomentumMatrix(A_G_);
    minus.noalias() = A_G_.bottomRows<3>() * v;
    bias_ = (plus - minus) / (2 * eps);
  }
  Eigen::Vector3d L;
  L.noalias() = A_ * v;  // into a fixed-size vector: no temporary
  b_ = rate_ + kd_ * (reference_ - L) - bias_;
}

}  // namespace mot::tasks::acceleration

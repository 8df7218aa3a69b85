#include "mot/tasks/velocity/gaze.h"
#include "mot/common/names.h"

#include <stdexcept>

#include "velocity_utils.h"

namespace mot::tasks::velocity {

Gaze::Gaze(model::ModelRef model, std::string_view link, const Eigen::Vector3d& axis, std::string name)
    : Task(orLinkName(std::move(name), link), 3, model->nv()), model_(model) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  link_ = model->linkId(link);
  if (!(axis.norm() > 0)) throw std::invalid_argument("Gaze '" + this->name() + "': axis must be non-zero");
  axis_ = axis.normalized();
  J_.setZero(6, model->nv());
  M_.setZero(3, model->nv());
  Eigen::Isometry3d T;
  model->getPose(link_, T);
  target_ = T * axis_;
}

void Gaze::computeAB() {
  Eigen::Isometry3d T;
  model_.getPose(link_, T);
  model_.getJacobian(link_, J_);
  const Eigen::Matrix3d& R = T.linear();
  const Eigen::Vector3d u = target_ - T.translation();
  const double d = u.norm();
  if (!(d > 1e-9)) {  // target at the link origin: the direction is undefined
    A_.setZero();
    b_.setZero();
    s_ = axis_;
    error_.setZero();
    return;
  }
  s_ = R.transpose() * u / d;
  // ∂s/∂v = (I − s sᵀ)/d · Rᵀ (−J_p + [u]× J_ω)
  M_.noalias() = skew(u) * J_.bottomRows<3>();
  M_ -= J_.topRows<3>();
  const Eigen::Matrix3d P = (Eigen::Matrix3d::Identity() - s_ * s_.transpose()) * R.transpose() / d;
  A_.noalias() = P * M_;
  error_ = sphereError(s_, axis_);  // the geodesic error from s to the axis (mot/common/math.h)
  b_ = lambda_ * error_;
}

}  // namespace mot::tasks::velocity

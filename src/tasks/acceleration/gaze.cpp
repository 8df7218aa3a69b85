#include "mot/tasks/acceleration/gaze.h"

#include <stdexcept>

#include "mot/common/names.h"
#include "mot/common/math.h"

#include "mot/tasks/gaze_rows.h"

namespace mot::tasks::acceleration {

Gaze::Gaze(model::ModelRef model, std::string_view link, const Eigen::Vector3d& axis, std::string name)
    : AccelerationTask(orLinkName(std::move(name), link), 3, model, 100.0),
      feature_(model, link),
      B_(Eigen::MatrixXd::Zero(3, model->nv())) {
  if (!(axis.norm() > 0) || !axis.allFinite())
    throw std::invalid_argument("acceleration::Gaze '" + this->name() + "': the axis must be finite and non-zero");
  axis_ = axis.normalized();
  feature_.update();
  target_ = feature_.pose() * axis_;
}

void Gaze::computeAB() {
  feature_.update();
  feature_.updateRates();
  if (!rows_.compute(feature_.pose(), feature_.J(), target_, B_, A_)) {  // the target at the link origin
    A_.setZero();
    b_.setZero();
    s_ = axis_;
    s_dot_.setZero();
    error_.setZero();
    return;
  }
  const Eigen::Matrix3d& Rt = rows_.Rt;
  const Eigen::Vector3d& u = rows_.u;
  const Eigen::Matrix3d& P = rows_.P;
  const double d = rows_.d;
  s_ = rows_.s;
  // The rates (the header's c), from the link's twist and J̇v.
  const Eigen::Vector3d p_dot = feature_.twist().head<3>(), omega = feature_.twist().tail<3>();
  const Eigen::Vector3d a = feature_.jdotV().head<3>(), alpha = feature_.jdotV().tail<3>();
  const Eigen::Vector3d z = -p_dot + u.cross(omega);
  const Eigen::Vector3d w_dot = Rt * z;
  const Eigen::Vector3d c_w = Rt * (-omega.cross(z) - a - p_dot.cross(omega) + u.cross(alpha));
  s_dot_ = P * w_dot;
  const double r_dot = s_.dot(w_dot);
  // c's tangent part: its part along s, −|ṡ|² (s stays unit), is no row of A's (A's rows are tangent).
  const Eigen::Vector3d c = P * c_w - 2.0 * r_dot * s_dot_ / d;
  error_ = sphereError(s_, axis_);
  b_ = kp_ * error_ - kd_ * s_dot_ - c;
}

}  // namespace mot::tasks::acceleration

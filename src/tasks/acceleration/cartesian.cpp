#include "mot/tasks/acceleration/cartesian.h"
#include "mot/common/names.h"
#include "mot/common/checks.h"

#include "mot/common/math.h"

namespace mot::tasks::acceleration {

Cartesian::Cartesian(model::ModelRef model, std::string_view link, std::string_view base_link, std::string name)
    : AccelerationTask(orLinkName(std::move(name), link), 6, model, 100.0), feature_(model, link, base_link) {
  twist_ref_.setZero();
  acc_ref_.setZero();
  error_.setZero();
  feature_.update();  // pose() is the current one from construction on
  reference_ = feature_.pose();
}

void Cartesian::resetReference() {
  feature_.readPose(reference_);
  twist_ref_.setZero();
  acc_ref_.setZero();
}

void Cartesian::setReference(const Eigen::Isometry3d& base_T_ref) {
  requireFinite(base_T_ref.matrix(), "acceleration::Cartesian", name(), "the pose reference");
  reference_ = base_T_ref;
  twist_ref_.setZero();
  acc_ref_.setZero();
}

void Cartesian::setReference(const Eigen::Isometry3d& base_T_ref, const model::Vector6d& twist,
                             const model::Vector6d& acceleration) {
  const char* const who = "acceleration::Cartesian";
  requireFinite(base_T_ref.matrix(), who, name(), "the pose reference");
  requireFinite(twist, who, name(), "the twist reference");
  requireFinite(acceleration, who, name(), "the acceleration reference");
  reference_ = base_T_ref;
  twist_ref_ = twist;
  acc_ref_ = acceleration;
}

void Cartesian::setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                                  const Eigen::Vector3d& acceleration) {
  Eigen::Isometry3d T = reference_;
  T.translation() = p;
  model::Vector6d twist = model::Vector6d::Zero(), rate = model::Vector6d::Zero();
  // A trajectory's rates are base-frame; body-frame rows take them in the link's axes (at the last update).
  const Eigen::Matrix3d Rt = feature_.rowRotation();
  twist.head<3>() = Rt * velocity;
  rate.head<3>() = Rt * acceleration;
  setReference(T, twist, rate);
}

void Cartesian::computeAB() {
  feature_.update();
  feature_.updateRates();
  const Eigen::Isometry3d& pose = feature_.pose();
  error_.head<3>() = reference_.translation() - pose.translation();
  error_.tail<3>() = rotationLog(reference_.linear() * pose.linear().transpose());
  if (!feature_.isBodyFrame()) {
    A_ = feature_.J();
    b_ = acc_ref_ + kd_ * (twist_ref_ - feature_.twist()) + kp_ * error_ - feature_.jdotV();
    return;
  }
  const Eigen::Matrix3d Rt = feature_.rowRotation();
  A_.topRows<3>().noalias() = Rt * feature_.J().topRows<3>();
  A_.bottomRows<3>().noalias() = Rt * feature_.J().bottomRows<3>();
  const model::Vector6d base_rows = kp_ * error_ - kd_ * feature_.twist() - feature_.jdotV();
  b_.head<3>() = acc_ref_.head<3>() + kd_ * twist_ref_.head<3>() + Rt * base_rows.head<3>();
  b_.tail<3>() = acc_ref_.tail<3>() + kd_ * twist_ref_.tail<3>() + Rt * base_rows.tail<3>();
}

}  // namespace mot::tasks::acceleration

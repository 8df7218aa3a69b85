#include "mot/tasks/acceleration/cartesian.h"
#include "mot/common/checks.h"

#include "mot/common/math.h"

namespace mot::tasks::acceleration {

Cartesian::Cartesian(std::string name, const model::ModelInterface& model, std::string_view link,
                     std::string_view base_link)
    : AccelerationTask(std::move(name), 6, model, 100.0),
      link_(model.linkId(link)),
      base_(base_link == "world" ? -1 : model.linkId(base_link)) {
  twist_ref_.setZero();
  acc_ref_.setZero();
  error_.setZero();
  twist_.setZero();
  jdot_v_.setZero();
  base_twist_.setZero();
  base_jdot_v_.setZero();
  relativeState();
  reference_ = pose_;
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
  twist.head<3>() = velocity;
  rate.head<3>() = acceleration;
  setReference(T, twist, rate);
}

void Cartesian::relativeState() {
  model_.getPose(link_, pose_);
  model_.getTwist(link_, twist_);
  model_.getJdotTimesV(link_, jdot_v_);
  if (base_ < 0) return;
  // World quantities of both links, then the relative ones in the base frame (the header's formula).
  model_.getPose(base_, base_pose_);
  model_.getTwist(base_, base_twist_);
  model_.getJdotTimesV(base_, base_jdot_v_);
  const Eigen::Matrix3d Rb = base_pose_.linear();
  const Eigen::Vector3d r = pose_.translation() - base_pose_.translation();
  const Eigen::Vector3d r_dot = twist_.head<3>() - base_twist_.head<3>();
  const Eigen::Vector3d wb = base_twist_.tail<3>(), w_rel = twist_.tail<3>() - wb;
  const Eigen::Vector3d a = jdot_v_.head<3>() - base_jdot_v_.head<3>() - base_jdot_v_.tail<3>().cross(r) -
                            2.0 * wb.cross(r_dot) + wb.cross(wb.cross(r));
  const Eigen::Vector3d alpha = jdot_v_.tail<3>() - base_jdot_v_.tail<3>() - wb.cross(w_rel);
  jdot_v_.head<3>().noalias() = Rb.transpose() * a;
  jdot_v_.tail<3>().noalias() = Rb.transpose() * alpha;
  twist_.head<3>().noalias() = Rb.transpose() * (r_dot - wb.cross(r));
  twist_.tail<3>().noalias() = Rb.transpose() * w_rel;
  pose_ = base_pose_.inverse(Eigen::Isometry) * pose_;
}

void Cartesian::computeAB() {
  relativeState();
  if (base_ < 0)
    model_.getJacobian(link_, A_);
  else
    model_.getRelativeJacobian(link_, base_, A_);
  error_.head<3>() = reference_.translation() - pose_.translation();
  error_.tail<3>() = rotationLog(reference_.linear() * pose_.linear().transpose());
  b_ = acc_ref_ + kd_ * (twist_ref_ - twist_) + kp_ * error_ - jdot_v_;
}

}  // namespace mot::tasks::acceleration

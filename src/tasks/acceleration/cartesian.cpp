#include "mot/tasks/acceleration/cartesian.h"

#include "mot/common/math.h"

namespace mot::tasks::acceleration {

Cartesian::Cartesian(std::string name, const model::ModelInterface& model, std::string_view link)
    : AccelerationTask(std::move(name), 6, model, 100.0), link_(model.linkId(link)) {
  model.getPose(link_, reference_);
  pose_ = reference_;
  twist_ref_.setZero();
  acc_ref_.setZero();
  error_.setZero();
  twist_.setZero();
  jdot_v_.setZero();
}

void Cartesian::setReference(const Eigen::Isometry3d& world_T_ref) {
  reference_ = world_T_ref;
  twist_ref_.setZero();
  acc_ref_.setZero();
}

void Cartesian::setReference(const Eigen::Isometry3d& world_T_ref, const model::Vector6d& twist,
                             const model::Vector6d& acceleration) {
  reference_ = world_T_ref;
  twist_ref_ = twist;
  acc_ref_ = acceleration;
}

void Cartesian::computeAB() {
  model_.getPose(link_, pose_);
  model_.getJacobian(link_, A_);
  model_.getTwist(link_, twist_);
  model_.getJdotTimesV(link_, jdot_v_);
  error_.head<3>() = reference_.translation() - pose_.translation();
  error_.tail<3>() = rotationLog(reference_.linear() * pose_.linear().transpose());
  b_ = acc_ref_ + kd_ * (twist_ref_ - twist_) + kp_ * error_ - jdot_v_;
}

}  // namespace mot::tasks::acceleration

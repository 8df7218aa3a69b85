#include "mot/tasks/acceleration/com.h"
#include "mot/common/checks.h"

namespace mot::tasks::acceleration {

CoM::CoM(model::ModelRef model, std::string name) : AccelerationTask(std::move(name), 3, model, 100.0) {
  model->getCOM(reference_);
  velocity_ref_.setZero();
  acc_ref_.setZero();
  com_ = reference_;
  com_velocity_.setZero();
  jdot_v_.setZero();
  error_.setZero();
}

void CoM::setReference(const Eigen::Vector3d& position) { setReference(position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()); }

void CoM::setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       const Eigen::Vector3d& acceleration) {
  const char* const who = "acceleration::CoM";
  requireFinite(position, who, name(), "the position reference");
  requireFinite(velocity, who, name(), "the velocity reference");
  requireFinite(acceleration, who, name(), "the acceleration reference");
  reference_ = position;
  velocity_ref_ = velocity;
  acc_ref_ = acceleration;
}

void CoM::computeAB() {
  model_.getCOM(com_);
  model_.getCOMJacobian(A_);
  model_.getCOMVelocity(com_velocity_);
  model_.getCOMJdotTimesV(jdot_v_);
  error_ = reference_ - com_;
  b_ = acc_ref_ + kd_ * (velocity_ref_ - com_velocity_) + kp_ * error_ - jdot_v_;
}

}  // namespace mot::tasks::acceleration

#include "mot/tasks/force/com.h"
#include "mot/common/checks.h"

#include <stdexcept>

#include "mot/common/math.h"

namespace mot::tasks::force {

CoM::CoM(mot::force::ContactsRef contacts, std::string name)
    : Task(std::move(name), 6, contacts->n()), contacts_(contacts) {
  keepAlive(contacts.ptr());
  setBlocks(contacts->blocks());
}

void CoM::setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  requireFinite(position, "force::CoM", name(), "the position reference");
  requireFinite(velocity, "force::CoM", name(), "the velocity reference");
  position_ref_ = position;
  velocity_ref_ = velocity;
}

void CoM::setGains(double kp, double kd) {
  if (!(kp >= 0) || !(kd >= 0)) throw std::invalid_argument("force::CoM '" + name() + "': gains must be >= 0");
  kp_ = kp;
  kd_ = kd;
}

void CoM::computeAB() {
  const auto& model = contacts_.model();
  Eigen::Vector3d c, c_dot;
  model.getCOM(c);
  acceleration_d_ = acceleration_ref_;
  if (kp_ > 0) acceleration_d_ += kp_ * (position_ref_ - c);
  if (kd_ > 0) {
    model.getCOMVelocity(c_dot);
    acceleration_d_ += kd_ * (velocity_ref_ - c_dot);
  }
  A_.setZero();
  Eigen::Isometry3d T;
  for (int i = 0; i < contacts_.size(); ++i) {
    const int k = contacts_.offset(i);
    contacts_.pose(i, T);
    A_.block<3, 3>(0, k).setIdentity();
    A_.block<3, 3>(3, k) = skew(T.translation() - c);
    if (contacts_.type() == mot::force::ContactType::Surface) A_.block<3, 3>(3, k + 3).setIdentity();
  }
  b_.head<3>() = model.getMass() * (acceleration_d_ - model.gravityVector());
  b_.tail<3>() = angular_rate_ref_;
}

}  // namespace mot::tasks::force

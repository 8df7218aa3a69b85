#include "mot/constraints/velocity/com_velocity.h"

#include <stdexcept>

namespace mot::constraints::velocity {

CoMVelocity::CoMVelocity(model::ModelRef model, const Eigen::Vector3d& velocity_max, std::string name)
    : Constraint(std::move(name), model->nv(), 3, false), model_(model) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  setLimits(velocity_max);
}

void CoMVelocity::setLimits(const Eigen::Vector3d& velocity_max) {
  if ((velocity_max.array() < 0).any() || velocity_max.hasNaN())
    throw std::invalid_argument("CoMVelocity '" + name() + "': limits must be >= 0");
  max_ = velocity_max;
}

void CoMVelocity::computeConstraint() {
  model_.getCOMJacobian(A_);
  lA_ = -max_;
  uA_ = max_;
}

}  // namespace mot::constraints::velocity

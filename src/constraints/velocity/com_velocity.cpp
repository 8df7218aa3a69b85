#include "mot/constraints/velocity/com_velocity.h"

#include <stdexcept>

#include "mot/common/shared_owner.h"

namespace mot::constraints::velocity {

CoMVelocity::CoMVelocity(const model::ModelInterface& model, const Eigen::Vector3d& velocity_max, std::string name)
    : Constraint(std::move(name), model.nv(), 3, false), model_(model) {
  setBlocks({{kVelocityBlock, model.nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(ownerOf(model, "constraint '" + this->name() + "'", "model"));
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

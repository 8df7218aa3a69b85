#include "mot/constraints/velocity/cartesian_velocity.h"
#include "mot/common/names.h"

#include <stdexcept>

namespace mot::constraints::velocity {

CartesianVelocity::CartesianVelocity(model::ModelRef model, std::string_view link, const model::Vector6d& twist_max,
                                     std::string_view base_link, std::string name)
    : Constraint(orLinkName(std::move(name), link), model->nv(), 6, false), model_(model) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  link_ = model->linkId(link);
  base_ = base_link == "world" ? -1 : model->linkId(base_link);
  setLimits(twist_max);
}

void CartesianVelocity::setLimits(const model::Vector6d& twist_max) {
  if ((twist_max.array() < 0).any() || twist_max.hasNaN())
    throw std::invalid_argument("CartesianVelocity '" + name() + "': limits must be >= 0");
  max_ = twist_max;
}

void CartesianVelocity::computeConstraint() {
  if (base_ < 0)
    model_.getJacobian(link_, A_);
  else
    model_.getRelativeJacobian(link_, base_, A_);
  lA_ = -max_;
  uA_ = max_;
}

}  // namespace mot::constraints::velocity

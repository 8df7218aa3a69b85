#include "mot/constraints/velocity/velocity_limits.h"

#include <stdexcept>

namespace mot::constraints::velocity {

VelocityLimits::VelocityLimits(const model::ModelInterface& model, double scale, std::string name)
    : Constraint(std::move(name), model.nv(), 0, true) {
  setBlocks({{kVelocityBlock, model.nv()}});  // x = v: mixing families is refused (AutoStack)
  if (!(scale > 0.0)) throw std::invalid_argument("VelocityLimits '" + this->name() + "': scale must be > 0");
  setLimits(scale * model.vMax());
}

void VelocityLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& v_max) {
  if (v_max.size() != n() || (v_max.array() < 0).any())
    throw std::invalid_argument("VelocityLimits '" + name() + "': limits must have size nv = " + std::to_string(n()) +
                                " and be >= 0");
  v_max_ = v_max;
}

void VelocityLimits::computeConstraint() {
  lower_ = -v_max_;
  upper_ = v_max_;
}

}  // namespace mot::constraints::velocity

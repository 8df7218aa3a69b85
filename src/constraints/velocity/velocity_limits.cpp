#include "mot/constraints/velocity/velocity_limits.h"

#include <stdexcept>

#include "mot/constraints/limit_checks.h"

namespace mot::constraints::velocity {

VelocityLimits::VelocityLimits(model::ModelRef model, double scale, std::string name)
    : Constraint(std::move(name), model->nv(), 0, true), v_names_(model->vNames()) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  if (!(scale > 0.0)) throw std::invalid_argument("VelocityLimits '" + this->name() + "': scale must be > 0");
  setLimits(scale * model->vMax());
}

void VelocityLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& v_max) {
  checkMagnitudeLimits(v_names_, v_max, "VelocityLimits '" + name() + "'", "velocity limit", false);
  v_max_ = v_max;
}

void VelocityLimits::computeConstraint() {
  lower_ = -v_max_;
  upper_ = v_max_;
}

}  // namespace mot::constraints::velocity

#include "mot/constraints/acceleration/velocity_limits.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints::acceleration {

VelocityLimits::VelocityLimits(model::ModelRef model, double dt, double scale, std::string name)
    : Constraint(std::move(name), model->nv(), 0, true),
      model_(model),
      dt_(dt),
      first_(model->isFloatingBase() ? 6 : 0),
      v_max_(scale * model->vMax()) {
  keepAlive(model.ptr());
  setBlocks({{kAccelerationBlock, model->nv()}});
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("acceleration::VelocityLimits '" + this->name() + "': dt must be finite and > 0");
  if (!(scale > 0 && scale <= 1))
    throw std::invalid_argument("acceleration::VelocityLimits '" + this->name() + "': scale must be in (0, 1]");
}

void VelocityLimits::computeConstraint() {
  const auto& v = model_.getJointVelocity();
  for (int i = first_; i < model_.nv(); ++i) {
    const double m = v_max_[i];
    const bool bounded = std::isfinite(m) && m > 0;
    lower_[i] = bounded ? (-m - v[i]) / dt_ : -kInf;
    upper_[i] = bounded ? (m - v[i]) / dt_ : kInf;
  }
}

}  // namespace mot::constraints::acceleration

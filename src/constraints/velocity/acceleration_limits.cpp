#include "mot/constraints/velocity/acceleration_limits.h"

#include <stdexcept>

namespace mot::constraints::velocity {

AccelerationLimits::AccelerationLimits(model::ModelRef model, double dt, double a_max,
                                       std::vector<Constraint::Ptr> within, std::string name)
    : BoxWithin("AccelerationLimits", model, dt, a_max, std::move(within), std::move(name)) {
  previous_.setZero(n());
}

void AccelerationLimits::setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != n() || !x.allFinite())
    throw std::invalid_argument(who() + ": previous solution must be finite, of size " + std::to_string(n()));
  previous_ = x;
}

void AccelerationLimits::computeConstraint() { computeBox(previous_, dt()); }

}  // namespace mot::constraints::velocity

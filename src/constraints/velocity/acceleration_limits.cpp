#include "mot/constraints/velocity/acceleration_limits.h"

#include <limits>
#include <stdexcept>

#include "yield_within.h"

namespace mot::constraints::velocity {

AccelerationLimits::AccelerationLimits(const model::ModelInterface& model, double dt, double a_max,
                                       std::vector<Constraint::Ptr> within, std::string name)
    : Constraint(std::move(name), model.nv(), 0, true), dt_(dt), within_(std::move(within)) {
  if (!(dt > 0.0)) throw std::invalid_argument("AccelerationLimits '" + this->name() + "': dt must be > 0");
  if (!(a_max > 0.0)) throw std::invalid_argument("AccelerationLimits '" + this->name() + "': a_max must be > 0");
  detail::checkWithin(within_, model.nv(), "AccelerationLimits '" + this->name() + "'");
  Eigen::VectorXd a = Eigen::VectorXd::Constant(model.nv(), a_max);
  if (model.isFloatingBase()) a.head<6>().setConstant(std::numeric_limits<double>::infinity());
  setLimits(a);
  previous_.setZero(model.nv());
}

void AccelerationLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& a_max) {
  if (a_max.size() != n() || !(a_max.array() > 0).all() || a_max.hasNaN())
    throw std::invalid_argument("AccelerationLimits '" + name() + "': limits must have size nv = " + std::to_string(n()) +
                                " and be > 0 (+inf for none)");
  a_max_ = a_max;
}

void AccelerationLimits::setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != n() || !x.allFinite())
    throw std::invalid_argument("AccelerationLimits '" + name() + "': previous solution must be finite, of size " +
                                std::to_string(n()));
  previous_ = x;
}

void AccelerationLimits::computeConstraint() {
  for (int i = 0; i < n(); ++i) {
    const double step = a_max_[i] * dt_;  // +∞ stays ±∞
    lower_[i] = previous_[i] - step;
    upper_[i] = previous_[i] + step;
  }
  exceeded_ = detail::clampWithin(within_, lower_, upper_);
}

}  // namespace mot::constraints::velocity

#include "mot/constraints/velocity/jerk_limits.h"

#include <limits>
#include <stdexcept>

#include "yield_within.h"

namespace mot::constraints::velocity {

JerkLimits::JerkLimits(const model::ModelInterface& model, double dt, double j_max, std::vector<Constraint::Ptr> within,
                       std::string name)
    : Constraint(std::move(name), model.nv(), 0, true), dt_(dt), within_(std::move(within)) {
  if (!(dt > 0.0)) throw std::invalid_argument("JerkLimits '" + this->name() + "': dt must be > 0");
  if (!(j_max > 0.0)) throw std::invalid_argument("JerkLimits '" + this->name() + "': j_max must be > 0");
  detail::checkWithin(within_, model.nv(), "JerkLimits '" + this->name() + "'");
  Eigen::VectorXd j = Eigen::VectorXd::Constant(model.nv(), j_max);
  if (model.isFloatingBase()) j.head<6>().setConstant(std::numeric_limits<double>::infinity());
  setLimits(j);
  previous_.setZero(model.nv());
  previous2_.setZero(model.nv());
}

void JerkLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& j_max) {
  if (j_max.size() != n() || !(j_max.array() > 0).all() || j_max.hasNaN())
    throw std::invalid_argument("JerkLimits '" + name() + "': limits must have size nv = " + std::to_string(n()) +
                                " and be > 0 (+inf for none)");
  j_max_ = j_max;
}

void JerkLimits::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != n() || !x.allFinite())
    throw std::invalid_argument("JerkLimits '" + name() + "': the applied x must be finite, of size " + std::to_string(n()));
  previous2_ = previous_;
  previous_ = x;
}

void JerkLimits::computeConstraint() {
  for (int i = 0; i < n(); ++i) {
    const double step = j_max_[i] * dt_ * dt_;
    const double centre = 2.0 * previous_[i] - previous2_[i];
    lower_[i] = centre - step;
    upper_[i] = centre + step;
  }
  exceeded_ = detail::clampWithin(within_, lower_, upper_);
}

}  // namespace mot::constraints::velocity

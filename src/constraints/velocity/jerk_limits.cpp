#include "mot/constraints/velocity/jerk_limits.h"

#include <stdexcept>

namespace mot::constraints::velocity {

JerkLimits::JerkLimits(model::ModelRef model, double dt, double j_max, std::vector<Constraint::Ptr> within,
                       std::string name)
    : BoxWithin("JerkLimits", model, dt, j_max, std::move(within), std::move(name)) {
  previous_.setZero(n());
  previous2_.setZero(n());
  centre_.setZero(n());
}

void JerkLimits::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != n() || !x.allFinite())
    throw std::invalid_argument(who() + ": the applied x must be finite, of size " + std::to_string(n()));
  previous2_ = previous_;
  previous_ = x;
}

// The box around the previous velocity plus the previous change: 2 v_prev − v_prev2 ± j·dt².
void JerkLimits::computeConstraint() {
  centre_ = 2.0 * previous_ - previous2_;
  computeBox(centre_, dt() * dt());
}

}  // namespace mot::constraints::velocity

#include "mot/constraints/velocity/box_within.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace mot::constraints::velocity {

BoxWithin::BoxWithin(const char* kind, model::ModelRef model, double dt, double limit,
                     std::vector<Constraint::Ptr> within, std::string name)
    : Constraint(std::move(name), model->nv(), 0, true), kind_(kind), dt_(dt), within_(std::move(within)) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  if (!(dt > 0.0)) throw std::invalid_argument(who() + ": dt must be > 0");
  if (!(limit > 0.0)) throw std::invalid_argument(who() + ": the limit must be > 0");
  for (const auto& c : within_) {
    if (!c) throw std::invalid_argument(who() + ": a constraint to yield to is null");
    if (c->n() != n())
      throw std::invalid_argument(who() + ": constraint '" + c->name() + "' has " + std::to_string(c->n()) +
                                  " variables, expected nv = " + std::to_string(n()));
    if (!c->hasBounds())
      throw std::invalid_argument(who() + ": constraint '" + c->name() +
                                  "' has no bounds to yield to (give JointLimits, VelocityLimits, ...)");
  }
  Eigen::VectorXd limits = Eigen::VectorXd::Constant(n(), limit);
  if (model->isFloatingBase()) limits.head<6>().setConstant(std::numeric_limits<double>::infinity());
  setLimits(limits);
}

std::string BoxWithin::who() const { return std::string(kind_) + " '" + name() + "'"; }

void BoxWithin::setLimits(const Eigen::Ref<const Eigen::VectorXd>& limits) {
  if (limits.size() != n() || !(limits.array() > 0).all() || limits.hasNaN())
    throw std::invalid_argument(who() + ": limits must have size nv = " + std::to_string(n()) +
                                " and be > 0 (+inf for none)");
  limits_ = limits;
}

void BoxWithin::computeBox(const Eigen::VectorXd& centre, double scale) {
  exceeded_ = 0;
  for (int i = 0; i < n(); ++i) {
    const double step = limits_[i] * scale;  // +∞ stays ±∞
    const double lo = centre[i] - step, hi = centre[i] + step;
    lower_[i] = lo;
    upper_[i] = hi;
    for (const auto& c : within_) {
      const double l = c->lowerBound()[i], u = c->upperBound()[i];
      if (!(l <= u)) continue;  // a contradictory child is its own problem; clamping into it is undefined
      lower_[i] = std::clamp(lower_[i], l, u);
      upper_[i] = std::clamp(upper_[i], l, u);
    }
    // Only yielding counts (the box reaching past the other bounds is the normal case, not an excess).
    if (lower_[i] > hi || upper_[i] < lo) ++exceeded_;
  }
}

}  // namespace mot::constraints::velocity

#pragma once
// Shared by AccelerationLimits and JerkLimits: checks the constraints a box yields to, and clamps the box
// into each of their intervals in turn (see acceleration_limits.h). Private to src/constraints/velocity.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "mot/constraints/constraint.h"

namespace mot::constraints::velocity::detail {

inline void checkWithin(const std::vector<Constraint::Ptr>& within, int n, const std::string& who) {
  for (const auto& c : within) {
    if (!c) throw std::invalid_argument(who + ": a constraint to yield to is null");
    if (c->n() != n)
      throw std::invalid_argument(who + ": constraint '" + c->name() + "' has " + std::to_string(c->n()) +
                                  " variables, expected nv = " + std::to_string(n));
    if (!c->hasBounds())
      throw std::invalid_argument(who + ": constraint '" + c->name() +
                                  "' has no bounds to yield to (give JointLimits, VelocityLimits, ...)");
  }
}

/// Clamps [lower, upper] into every `within` interval; returns the number of coordinates that moved.
inline int clampWithin(const std::vector<Constraint::Ptr>& within, Eigen::VectorXd& lower, Eigen::VectorXd& upper) {
  int moved = 0;
  for (Eigen::Index i = 0; i < lower.size(); ++i) {
    const double lo = lower[i], hi = upper[i];
    for (const auto& c : within) {
      const double l = c->lowerBound()[i], u = c->upperBound()[i];
      if (!(l <= u)) continue;  // a contradictory child is its own problem; clamping into it is undefined
      lower[i] = std::clamp(lower[i], l, u);
      upper[i] = std::clamp(upper[i], l, u);
    }
    if (lower[i] != lo || upper[i] != hi) {
      // Only yielding counts (the box reaching past the other bounds is the normal case, not an excess).
      if (lower[i] > hi || upper[i] < lo) ++moved;
    }
  }
  return moved;
}

}  // namespace mot::constraints::velocity::detail

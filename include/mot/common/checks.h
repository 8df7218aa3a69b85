#pragma once
// Input checks shared by every task and constraint: a bad value is refused where it enters, by name, so that
// it never reaches a solve as a NaN (which a solver can only report as an InvalidProblem with no culprit).
#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace mot {

/// Throws std::invalid_argument("<type> '<name>': <what> is not finite: <x>") when x holds a NaN or an
/// infinity, e.g. "velocity::CoM 'com': the position reference is not finite: [0.1 nan 0.3]". Allocates only
/// to throw: setters called every cycle stay allocation-free.
template <class Derived>
void requireFinite(const Eigen::DenseBase<Derived>& x, const char* type, const std::string& name, const char* what) {
  if (x.allFinite()) return;
  std::string values;
  for (Eigen::Index r = 0; r < x.rows(); ++r)
    for (Eigen::Index c = 0; c < x.cols(); ++c) values += (values.empty() ? "" : " ") + std::to_string(x.derived().coeff(r, c));
  throw std::invalid_argument(std::string(type) + " '" + name + "': " + what + " is not finite: [" + values + "]");
}

}  // namespace mot

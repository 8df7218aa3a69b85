#include "mot/constraints/limit_checks.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mot::constraints {

namespace {
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}
}  // namespace

void checkPositionLimits(const model::ModelInterface& model, const Eigen::Ref<const Eigen::VectorXd>& q_min,
                         const Eigen::Ref<const Eigen::VectorXd>& q_max, const std::string& who) {
  if (q_min.size() != model.nq() || q_max.size() != model.nq())
    throw std::invalid_argument(who + ": position limits must have size nq = " + std::to_string(model.nq()) + " (got " +
                                std::to_string(q_min.size()) + " and " + std::to_string(q_max.size()) + ")");
  for (int iq = model.isFloatingBase() ? 7 : 0; iq < model.nq(); ++iq) {
    const double lo = q_min[iq], hi = q_max[iq];
    if (std::isnan(lo) || std::isnan(hi) || lo > hi)
      throw std::invalid_argument(who + ": the position limits of '" + model.qNames()[static_cast<std::size_t>(iq)] +
                                  "' must be ordered and not NaN (got [" + number(lo) + ", " + number(hi) + "])");
  }
}

void checkMagnitudeLimits(const std::vector<std::string>& v_names, const Eigen::Ref<const Eigen::VectorXd>& limits,
                          const std::string& who, const char* what, bool positive, int first) {
  const int nv = static_cast<int>(v_names.size());
  if (limits.size() != nv)
    throw std::invalid_argument(who + ": the " + what + "s must have size nv = " + std::to_string(nv) + " (got " +
                                std::to_string(limits.size()) + ")");
  for (int i = first; i < nv; ++i) {
    const double x = limits[i];
    if (positive ? !(x > 0) : !(x >= 0))
      throw std::invalid_argument(who + ": the " + what + " of '" + v_names[static_cast<std::size_t>(i)] +
                                  "' must be " + (positive ? "> 0" : ">= 0") + " (+inf for none; got " + number(x) + ")");
  }
}

}  // namespace mot::constraints

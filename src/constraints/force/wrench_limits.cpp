#include "mot/constraints/force/wrench_limits.h"

#include <stdexcept>

namespace mot::constraints::force {

WrenchLimits::WrenchLimits(mot::force::ContactsRef contacts, double limit, std::string name)
    : WrenchLimits(contacts, Eigen::VectorXd::Constant(contacts->wrenchSize(), -limit),
                   Eigen::VectorXd::Constant(contacts->wrenchSize(), limit), std::move(name)) {}

WrenchLimits::WrenchLimits(mot::force::ContactsRef contacts, const Eigen::Ref<const Eigen::VectorXd>& lower,
                           const Eigen::Ref<const Eigen::VectorXd>& upper, std::string name)
    : Constraint(std::move(name), contacts->n(), 0, true),
      contacts_(contacts),
      lower_limits_(contacts->n()),
      upper_limits_(contacts->n()) {
  keepAlive(contacts.ptr());
  setBlocks(contacts->blocks());
  for (int i = 0; i < contacts->size(); ++i) setLimits(contacts->linkName(i), lower, upper);
}

void WrenchLimits::setLimits(std::string_view link, const Eigen::Ref<const Eigen::VectorXd>& lower,
                             const Eigen::Ref<const Eigen::VectorXd>& upper) {
  const int w = contacts_.wrenchSize();
  if (lower.size() != w || upper.size() != w || lower.hasNaN() || upper.hasNaN() || (lower.array() > upper.array()).any())
    throw std::invalid_argument("force::WrenchLimits '" + name() + "': limits of '" + std::string(link) +
                                "' must have size " + std::to_string(w) + ", no NaN, lower <= upper");
  const int k = contacts_.offset(contacts_.index(link));
  lower_limits_.segment(k, w) = lower;
  upper_limits_.segment(k, w) = upper;
}

void WrenchLimits::computeConstraint() {
  lower_ = lower_limits_;
  upper_ = upper_limits_;
}

}  // namespace mot::constraints::force

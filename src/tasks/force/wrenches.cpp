#include "mot/tasks/force/wrenches.h"

#include <stdexcept>

namespace mot::tasks::force {

Wrenches::Wrenches(mot::force::ContactsRef contacts, std::string name)
    : Task(std::move(name), contacts->n(), contacts->n()), contacts_(contacts), reference_(Eigen::VectorXd::Zero(contacts->n())) {
  keepAlive(contacts.ptr());
  setBlocks(contacts->blocks());
}

void Wrenches::setReference(const Eigen::Ref<const Eigen::VectorXd>& wrenches) {
  if (wrenches.size() != reference_.size() || !wrenches.allFinite())
    throw std::invalid_argument("force::Wrenches '" + name() + "': references must be finite, of size " +
                                std::to_string(reference_.size()));
  reference_ = wrenches;
}

void Wrenches::setReference(std::string_view link, const Eigen::Ref<const Eigen::VectorXd>& wrench) {
  const int i = contacts_.index(link);
  if (wrench.size() != contacts_.wrenchSize() || !wrench.allFinite())
    throw std::invalid_argument("force::Wrenches '" + name() + "': the reference of '" + std::string(link) +
                                "' must be finite, of size " + std::to_string(contacts_.wrenchSize()));
  reference_.segment(contacts_.offset(i), contacts_.wrenchSize()) = wrench;
}

void Wrenches::computeAB() {
  A_.setIdentity();
  b_ = reference_;
}

Regularization::Regularization(mot::force::ContactsRef contacts, double weight, std::string name)
    : Wrenches(contacts, std::move(name)) {
  setWeight(weight);
}

}  // namespace mot::tasks::force

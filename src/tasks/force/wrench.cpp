#include "mot/tasks/force/wrench.h"

#include <stdexcept>

namespace mot::tasks::force {

Wrench::Wrench(mot::force::ContactsRef contacts, std::string_view link, std::string name)
    : Task(name.empty() ? "wrench_" + std::string(link) : std::move(name), contacts->wrenchSize(), contacts->n()),
      offset_(contacts->offset(contacts->index(link))),
      reference_(Eigen::VectorXd::Zero(contacts->wrenchSize())) {
  setBlocks(contacts->blocks());
}

void Wrench::setReference(const Eigen::Ref<const Eigen::VectorXd>& wrench) {
  if (wrench.size() != reference_.size() || !wrench.allFinite())
    throw std::invalid_argument("force::Wrench '" + name() + "': reference must be finite, of size " +
                                std::to_string(reference_.size()));
  reference_ = wrench;
}

void Wrench::computeAB() {
  A_.setZero();
  A_.middleCols(offset_, rows()).setIdentity();
  b_ = reference_;
}

}  // namespace mot::tasks::force

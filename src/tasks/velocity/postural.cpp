#include "mot/tasks/velocity/postural.h"

#include <stdexcept>

namespace mot::tasks::velocity {

Postural::Postural(const model::ModelInterface& model, std::string name)
    : Task(std::move(name), model.nv(), model.nv()), model_(model) {
  A_.setIdentity();
  q_ref_ = model.getJointPosition();
  v_ref_.setZero(model.nv());
  error_.setZero(model.nv());
}

void Postural::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref) {
  if (q_ref.size() != model_.nq())
    throw std::invalid_argument("Postural '" + name() + "': reference must have size nq = " +
                                std::to_string(model_.nq()));
  if (!q_ref.allFinite()) throw std::invalid_argument("Postural '" + name() + "': reference is not finite");
  q_ref_ = q_ref;
}

void Postural::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref) {
  if (v_ref.size() != model_.nv())
    throw std::invalid_argument("Postural '" + name() + "': velocity reference must have size nv = " +
                                std::to_string(model_.nv()));
  setReference(q_ref);
  v_ref_ = v_ref;
}

void Postural::computeAB() {
  A_.setIdentity();  // the base class may have zeroed it (inactive, masks)
  model_.difference(q_ref_, model_.getJointPosition(), error_);
  b_ = v_ref_ + lambda_ * error_;
}

}  // namespace mot::tasks::velocity

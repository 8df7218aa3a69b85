#include "mot/tasks/acceleration/postural.h"

#include <stdexcept>

namespace mot::tasks::acceleration {

Postural::Postural(model::ModelRef model, std::string name, Coordinates coordinates)
    : AccelerationTask(std::move(name),
                       coordinates == Coordinates::Joints && model->isFloatingBase() ? model->nv() - 6 : model->nv(),
                       model, 100.0) {
  A_.rightCols(rows()).setIdentity();
  q_ref_ = model->getJointPosition();
  v_ref_.setZero(model->nv());
  a_ref_.setZero(model->nv());
  difference_.setZero(model->nv());
  error_.setZero(rows());
}

void Postural::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref) {
  if (q_ref.size() != model_.nq() || !q_ref.allFinite())
    throw std::invalid_argument("acceleration::Postural '" + name() + "': reference must be finite, of size nq = " +
                                std::to_string(model_.nq()));
  q_ref_ = q_ref;
  v_ref_.setZero();
  a_ref_.setZero();
}

void Postural::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref,
                            const Eigen::Ref<const Eigen::VectorXd>& a_ref) {
  if (v_ref.size() != model_.nv() || a_ref.size() != model_.nv() || !v_ref.allFinite() || !a_ref.allFinite())
    throw std::invalid_argument("acceleration::Postural '" + name() +
                                "': velocity and acceleration references must be finite, of size nv = " +
                                std::to_string(model_.nv()));
  setReference(q_ref);
  v_ref_ = v_ref;
  a_ref_ = a_ref;
}

void Postural::computeAB() {
  A_.setZero();
  A_.rightCols(rows()).setIdentity();
  model_.difference(q_ref_, model_.getJointPosition(), difference_);
  error_ = difference_.tail(rows());
  const int r = rows();
  b_ = a_ref_.tail(r) + kd_ * (v_ref_.tail(r) - model_.getJointVelocity().tail(r)) + kp_ * error_;
}

}  // namespace mot::tasks::acceleration

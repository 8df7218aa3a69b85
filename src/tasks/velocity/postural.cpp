#include "mot/tasks/velocity/postural.h"

#include <stdexcept>

namespace mot::tasks::velocity {

Postural::Postural(model::ModelRef model, std::string name, Coordinates coordinates)
    : Task(std::move(name), coordinates == Coordinates::Joints && model->isFloatingBase() ? model->nv() - 6 : model->nv(),
           model->nv()),
      model_(model),
      coordinates_(coordinates) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  A_.setZero();
  A_.rightCols(rows()).setIdentity();
  q_ref_ = model->getJointPosition();
  v_ref_.setZero(model->nv());
  difference_.setZero(model->nv());
  error_.setZero(rows());
  delta_.setZero(model->nv());
  delta_rate_.setZero(model->nv());
  q_commanded_ = q_ref_;
}

void Postural::setReferenceDisplacement(const Eigen::Ref<const Eigen::VectorXd>& delta,
                                        const Eigen::Ref<const Eigen::VectorXd>& rate) {
  delta_ = delta;
  delta_rate_ = rate;
  displaced_ = !delta_.isZero(0.0) || !delta_rate_.isZero(0.0);
}

void Postural::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref) {
  if (q_ref.size() != model_.nq())
    throw std::invalid_argument("Postural '" + name() + "': reference must have size nq = " +
                                std::to_string(model_.nq()));
  if (!q_ref.allFinite()) throw std::invalid_argument("Postural '" + name() + "': reference is not finite");
  q_ref_ = q_ref;
  q_commanded_ = q_ref;
  v_ref_.setZero();  // a posture alone is a still target
}

void Postural::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref) {
  if (v_ref.size() != model_.nv())
    throw std::invalid_argument("Postural '" + name() + "': velocity reference must have size nv = " +
                                std::to_string(model_.nv()));
  setReference(q_ref);
  v_ref_ = v_ref;  // after setReference(q_ref), which zeroes it
}

void Postural::computeAB() {
  A_.setZero();  // the base class may have zeroed it (inactive, masks)
  A_.rightCols(rows()).setIdentity();
  if (displaced_)
    model_.integrate(q_ref_, delta_, 1.0, q_commanded_);
  else
    q_commanded_ = q_ref_;
  model_.difference(q_commanded_, model_.getJointPosition(), difference_);
  error_ = difference_.tail(rows());
  b_ = v_ref_.tail(rows()) + lambda_ * error_;
  if (displaced_) b_ += delta_rate_.tail(rows());
}

}  // namespace mot::tasks::velocity

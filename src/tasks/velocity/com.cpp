#include "mot/tasks/velocity/com.h"
#include "mot/common/checks.h"

namespace mot::tasks::velocity {

CoM::CoM(model::ModelRef model, std::string name) : Task(std::move(name), 3, model->nv()), model_(model) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  resetReference();
}

void CoM::setReference(const Eigen::Vector3d& position) {
  requireFinite(position, "velocity::CoM", name(), "the position reference");
  reference_ = position;
  velocity_ref_.setZero();  // a position alone is a still target
}

void CoM::setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  requireFinite(position, "velocity::CoM", name(), "the position reference");
  requireFinite(velocity, "velocity::CoM", name(), "the velocity reference");
  reference_ = position;
  velocity_ref_ = velocity;
}

void CoM::resetReference() {
  model_.getCOM(reference_);
  velocity_ref_.setZero();
}

void CoM::computeAB() {
  model_.getCOM(com_);
  model_.getCOMJacobian(A_);
  error_ = reference_ - com_;
  b_ = velocity_ref_ + lambda_ * error_;
}

}  // namespace mot::tasks::velocity

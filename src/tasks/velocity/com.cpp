#include "mot/tasks/velocity/com.h"
#include "mot/common/checks.h"


namespace mot::tasks::velocity {

Com::Com(model::ModelRef model, std::string name) : Task(std::move(name), 3, model->nv()), model_(model) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  resetReference();
}

void Com::setReference(const Eigen::Vector3d& position) {
  requireFinite(position, "velocity::Com", name(), "the position reference");
  reference_ = position;
  velocity_ref_.setZero();  // a position alone is a still target
}

void Com::setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  requireFinite(position, "velocity::Com", name(), "the position reference");
  requireFinite(velocity, "velocity::Com", name(), "the velocity reference");
  reference_ = position;
  velocity_ref_ = velocity;
}

void Com::resetReference() {
  model_.getCOM(reference_);
  velocity_ref_.setZero();
}

void Com::computeAB() {
  model_.getCOM(com_);
  model_.getCOMJacobian(A_);
  error_ = reference_ - com_;
  b_ = velocity_ref_ + lambda_ * error_;
}

}  // namespace mot::tasks::velocity

#include "mot/tasks/velocity/angular_momentum.h"

#include "mot/common/shared_owner.h"

namespace mot::tasks::velocity {

AngularMomentum::AngularMomentum(const model::ModelInterface& model, std::string name)
    : Task(std::move(name), 3, model.nv()), model_(model) {
  setBlocks({{kVelocityBlock, model.nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(ownerOf(model, "task '" + this->name() + "'", "model"));
  AG_.setZero(6, model.nv());
}

void AngularMomentum::computeAB() {
  model_.getCentroidalMomentumMatrix(AG_);
  A_ = AG_.bottomRows<3>();
  b_ = reference_;
}

}  // namespace mot::tasks::velocity

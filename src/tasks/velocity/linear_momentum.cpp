#include "mot/tasks/velocity/linear_momentum.h"

#include "mot/common/shared_owner.h"

namespace mot::tasks::velocity {

LinearMomentum::LinearMomentum(const model::ModelInterface& model, std::string name)
    : Task(std::move(name), 3, model.nv()), model_(model) {
  setBlocks({{kVelocityBlock, model.nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(ownerOf(model, "task '" + this->name() + "'", "model"));
  AG_.setZero(6, model.nv());
}

void LinearMomentum::computeAB() {
  model_.getCentroidalMomentumMatrix(AG_);
  A_ = AG_.topRows<3>();
  b_ = reference_;
}

}  // namespace mot::tasks::velocity

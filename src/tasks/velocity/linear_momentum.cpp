#include "mot/tasks/velocity/linear_momentum.h"

namespace mot::tasks::velocity {

LinearMomentum::LinearMomentum(const model::ModelInterface& model, std::string name)
    : Task(std::move(name), 3, model.nv()), model_(model) {
  AG_.setZero(6, model.nv());
}

void LinearMomentum::computeAB() {
  model_.getCentroidalMomentumMatrix(AG_);
  A_ = AG_.topRows<3>();
  b_ = reference_;
}

}  // namespace mot::tasks::velocity

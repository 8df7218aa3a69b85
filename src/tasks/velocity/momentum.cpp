#include "mot/tasks/velocity/momentum.h"

#include "mot/common/checks.h"

namespace mot::tasks::velocity {

Momentum::Momentum(model::ModelRef model, Part part, std::string name)
    : Task(std::move(name), 3, model->nv()), model_(model), part_(part) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  AG_.setZero(6, model->nv());
}

void Momentum::setReference(const Eigen::Vector3d& reference) {
  requireFinite(reference, part_ == Part::Linear ? "velocity::LinearMomentum" : "velocity::AngularMomentum", name(),
                "the reference");
  reference_ = reference;
}

std::string Momentum::rowLabel(int row) const {
  static const char* const kAxes[3] = {"x", "y", "z"};
  return row >= 0 && row < 3 ? kAxes[row] : Task::rowLabel(row);
}

void Momentum::computeAB() {
  model_.getCentroidalMomentumMatrix(AG_);
  A_ = part_ == Part::Linear ? AG_.topRows<3>() : AG_.bottomRows<3>();
  b_ = reference_;
}

}  // namespace mot::tasks::velocity

#include "mot/tasks/velocity/manipulability.h"
#include "mot/common/names.h"

#include <Eigen/LU>
#include <cmath>

#include "velocity_utils.h"

namespace mot::tasks::velocity {

Manipulability::Manipulability(model::ModelRef model, std::string_view link, std::string_view base_link,
                               std::string name)
    : Task(orLinkName(std::move(name), link), model->nv(), model->nv()), model_(model), workspace_(model->clone()) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  link_ = model->linkId(link);
  base_ = base_link == "world" ? -1 : model->linkId(base_link);
  A_.setIdentity();
  J_.setZero(6, model->nv());
  gradient_.setZero(model->nv());
  qp_.setZero(model->nq());
  dv_.setZero(model->nv());
}

double Manipulability::manipulabilityOf(const model::ModelInterface& model) const {
  if (base_ < 0)
    model.getJacobian(link_, J_);
  else
    model.getRelativeJacobian(link_, base_, J_);
  JJt_.noalias() = J_ * J_.transpose();
  return std::sqrt(std::max(0.0, JJt_.determinant()));
}

void Manipulability::computeAB() {
  A_.setIdentity();
  const int first = (base_ >= 0 && model_.isFloatingBase()) ? 6 : 0;
  configurationGradient(*workspace_, [this] { return manipulabilityOf(*workspace_); }, eps_, first,
                        model_.getJointPosition(), dv_, qp_, gradient_);
  b_ = lambda_ * gradient_;
}

}  // namespace mot::tasks::velocity

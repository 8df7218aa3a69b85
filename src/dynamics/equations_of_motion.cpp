#include "mot/dynamics/equations_of_motion.h"

namespace mot::dynamics {

EquationsOfMotion::EquationsOfMotion(const model::ModelInterface& model, const force::Contacts* contacts)
    : model_(model), contacts_(contacts) {
  M_.setZero(model.nv(), model.nv());
  J_.setZero(6, model.nv());
  JcT_.setZero(model.nv(), contacts ? contacts->n() : 0);
  bias_.setZero(model.nv());
}

void EquationsOfMotion::update() {
  model_.getInertiaMatrix(M_);
  model_.getNonlinearTerms(bias_);
  bias_ += model_.jointDamping().cwiseProduct(model_.getJointVelocity());
  if (!contacts_) return;
  const int ws = contacts_->wrenchSize();
  for (int i = 0; i < contacts_->size(); ++i) {
    model_.getJacobian(contacts_->linkId(i), J_);
    JcT_.middleCols(contacts_->offset(i), ws) = J_.topRows(ws).transpose();
  }
}

}  // namespace mot::dynamics

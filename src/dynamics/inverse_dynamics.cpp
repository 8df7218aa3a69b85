#include "mot/dynamics/inverse_dynamics.h"

#include <algorithm>
#include <stdexcept>

#include "mot/common/shared_owner.h"

namespace mot::dynamics {

InverseDynamics::InverseDynamics(const model::ModelInterface& model)
    : model_owner_(ownerOf(model, "InverseDynamics", "model")), model_(model), nu_(model.nu()) {
  M_.setZero(model.nv(), model.nv());
  J_.setZero(6, model.nv());
  h_.setZero(model.nv());
  Mqdd_.setZero(model.nv());
  jtw_.setZero(model.nv());
  tau_full_.setZero(model.nv());
}

InverseDynamics::InverseDynamics(const model::ModelInterface& model, const force::Contacts& contacts)
    : InverseDynamics(model) {
  if (&contacts.model() != &model)
    throw std::invalid_argument("InverseDynamics: the contacts are built on another model");
  contacts_owner_ = ownerOf(contacts, "InverseDynamics", "contacts");
  contacts_ = &contacts;
}

void InverseDynamics::compute(const Eigen::Ref<const Eigen::VectorXd>& qddot,
                              const Eigen::Ref<const Eigen::VectorXd>& wrenches) {
  const int nw = contacts_ ? contacts_->n() : 0;
  if (qddot.size() != model_.nv() || wrenches.size() != nw)
    throw std::invalid_argument("InverseDynamics::compute: q̈ must have size nv = " + std::to_string(model_.nv()) +
                                " and the wrenches " + std::to_string(nw) + ", not " + std::to_string(qddot.size()) +
                                " and " + std::to_string(wrenches.size()));
  model_.getInertiaMatrix(M_);
  model_.getNonlinearTerms(h_);
  Mqdd_.noalias() = M_ * qddot;
  jtw_.setZero();
  if (contacts_) {
    const int ws = contacts_->wrenchSize();
    for (int i = 0; i < contacts_->size(); ++i) {
      model_.getJacobian(contacts_->linkId(i), J_);
      jtw_.noalias() += J_.topRows(ws).transpose() * wrenches.segment(contacts_->offset(i), ws);
    }
  }
  // The joints' viscous damping (the model's D, e.g. the URDF's <dynamics damping>) resists the motion.
  tau_full_ = Mqdd_ + h_ + model_.jointDamping().cwiseProduct(model_.getJointVelocity()) - jtw_;
}

double InverseDynamics::relativeBaseResidual() const {
  const int nb = model_.nv() - nu_;
  if (nb == 0) return 0.0;
  const double scale = std::max({1.0, Mqdd_.lpNorm<Eigen::Infinity>(), h_.lpNorm<Eigen::Infinity>(),
                                 jtw_.lpNorm<Eigen::Infinity>()});
  return tau_full_.head(nb).lpNorm<Eigen::Infinity>() / scale;
}

}  // namespace mot::dynamics

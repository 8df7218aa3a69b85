#include "mot/dynamics/inverse_dynamics.h"

#include <algorithm>
#include <stdexcept>

namespace mot::dynamics {
namespace {

std::shared_ptr<const force::Contacts> checkedContacts(const model::ModelInterface& model,
                                                       const force::ContactsRef& contacts) {
  if (&contacts->model() != &model)
    throw std::invalid_argument("InverseDynamics: the contacts are built on another model");
  return contacts.ptr();
}

}  // namespace

InverseDynamics::InverseDynamics(model::ModelRef model)
    : InverseDynamics(model, nullptr, Checked{}) {}

InverseDynamics::InverseDynamics(model::ModelRef model, std::shared_ptr<const force::Contacts> contacts, Checked)
    : model_(model),
      contacts_(contacts),
      nu_(model->nu()),
      eom_(model, contacts.get()) {
  Mqdd_.setZero(model->nv());
  jtw_.setZero(model->nv());
  tau_full_.setZero(model->nv());
}

InverseDynamics::InverseDynamics(model::ModelRef model, force::ContactsRef contacts)
    : InverseDynamics(model, checkedContacts(model, contacts), Checked{}) {}

void InverseDynamics::compute(const Eigen::Ref<const Eigen::VectorXd>& qddot,
                              const Eigen::Ref<const Eigen::VectorXd>& wrenches) {
  const int nw = contacts_ ? contacts_->n() : 0;
  if (qddot.size() != model_->nv() || wrenches.size() != nw)
    throw std::invalid_argument("InverseDynamics::compute: q̈ must have size nv = " + std::to_string(model_->nv()) +
                                " and the wrenches " + std::to_string(nw) + ", not " + std::to_string(qddot.size()) +
                                " and " + std::to_string(wrenches.size()));
  eom_.update();  // bias = h + D v: the joints' viscous damping (the URDF's <dynamics damping>) resists the motion
  Mqdd_.noalias() = eom_.M() * qddot;
  if (nw > 0)
    jtw_.noalias() = eom_.contactJacobianT() * wrenches;
  else
    jtw_.setZero();
  tau_full_ = Mqdd_ + eom_.bias() - jtw_;
}

double InverseDynamics::relativeBaseResidual() const {
  const int nb = model_->nv() - nu_;
  if (nb == 0) return 0.0;
  const double scale = std::max({1.0, Mqdd_.lpNorm<Eigen::Infinity>(), eom_.bias().lpNorm<Eigen::Infinity>(),
                                 jtw_.lpNorm<Eigen::Infinity>()});
  return tau_full_.head(nb).lpNorm<Eigen::Infinity>() / scale;
}

}  // namespace mot::dynamics

#include "mot/constraints/acceleration/torque_limits.h"

#include <cmath>
#include <stdexcept>

#include "mot/constraints/limit_checks.h"

namespace mot::constraints::acceleration {
namespace {

int variables(const model::ModelInterface& model, const force::Contacts* contacts) {
  if (contacts && &contacts->model() != &model)
    throw std::invalid_argument("acceleration::TorqueLimits: the contacts are built on another model");
  return model.nv() + (contacts ? contacts->n() : 0);
}

}  // namespace

TorqueLimits::TorqueLimits(model::ModelRef model, double scale, std::string name)
    : TorqueLimits(model, nullptr, scale, std::move(name), true) {}

TorqueLimits::TorqueLimits(model::ModelRef model, force::ContactsRef contacts, double scale,
                           std::string name)
    : TorqueLimits(model, contacts.ptr(), scale, std::move(name), true) {}

TorqueLimits::TorqueLimits(model::ModelRef model, std::shared_ptr<const force::Contacts> contacts,
                           const Eigen::Ref<const Eigen::VectorXd>& tau_max, std::string name)
    : TorqueLimits(model, contacts, 1.0, std::move(name), false) {
  setLimits(tau_max);
}

TorqueLimits::TorqueLimits(model::ModelRef model, std::shared_ptr<const force::Contacts> contacts, double scale,
                           std::string name, bool from_urdf)
    : Constraint(std::move(name), variables(model, contacts.get()), model->nu(), false),
      model_(model),
      contacts_(contacts.get()),
      first_(model->isFloatingBase() ? 6 : 0),
      scale_(scale),
      eom_(model, contacts.get()) {
  keepAlive(model.ptr());
  if (contacts) keepAlive(contacts);
  if (!(scale > 0) || !std::isfinite(scale))
    throw std::invalid_argument("acceleration::TorqueLimits '" + this->name() + "': scale must be finite and > 0");
  Blocks blocks{{kAccelerationBlock, model->nv()}};
  if (contacts)
    for (auto& b : contacts->blocks()) blocks.push_back(b);
  setBlocks(std::move(blocks));
  tau_max_.setZero(model->nv());
  for (int i = first_; from_urdf && i < model->nv(); ++i) {
    const double e = model->effortMax()[i];
    if (!(e > 0) || !std::isfinite(e))
      throw std::invalid_argument("acceleration::TorqueLimits '" + this->name() + "': joint '" +
                                  model->jointNameOfV(i) + "' has no effort limit in the URDF; give limits with "
                                  "setLimits() (or a TorqueLimits built from them)");
    tau_max_[i] = scale_ * e;
  }
}

void TorqueLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& tau_max) {
  // The same validation as velocity::TorqueLimits' (mot/constraints/limit_checks.h).
  checkMagnitudeLimits(model_.vNames(), tau_max, "acceleration::TorqueLimits '" + name() + "'", "torque limit", true, first_);
  tau_max_.setZero();
  tau_max_.tail(model_.nv() - first_) = scale_ * tau_max.tail(model_.nv() - first_);
}

std::string TorqueLimits::rowName(int row) const {
  if (row < 0 || row >= rows()) return Constraint::rowName(row);
  return name() + "[" + model_.jointNameOfV(first_ + row) + "]";
}

void TorqueLimits::computeConstraint() {
  const int nv = model_.nv(), nu = rows();
  eom_.update();  // the motors also overcome the joints' damping: bias = h + D v
  A_.leftCols(nv) = eom_.M().bottomRows(nu);
  if (contacts_) A_.rightCols(contacts_->n()) = -eom_.contactJacobianT().bottomRows(nu);
  lA_ = -tau_max_.tail(nu) - eom_.bias().tail(nu);
  uA_ = tau_max_.tail(nu) - eom_.bias().tail(nu);
}

}  // namespace mot::constraints::acceleration

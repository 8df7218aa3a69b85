#include "mot/tasks/acceleration/dynamic_feasibility.h"

#include <stdexcept>

namespace mot::tasks::acceleration {
namespace {

int checkedSize(const model::ModelInterface& model, const force::Contacts& contacts, const std::string& name) {
  if (!model.isFloatingBase())
    throw std::invalid_argument("acceleration::DynamicFeasibility '" + name + "': model '" + model.name() +
                                "' has a fixed base, so no unactuated dynamics (use acceleration::TorqueLimits)");
  if (&contacts.model() != &model)
    throw std::invalid_argument("acceleration::DynamicFeasibility '" + name + "': the contacts are built on another model");
  return model.nv() + contacts.n();
}

}  // namespace

DynamicFeasibility::DynamicFeasibility(model::ModelRef model, force::ContactsRef contacts,
                                       std::string name)
    : Task(name, 6, checkedSize(model, contacts, name)), model_(model), contacts_(contacts), eom_(model, contacts.ptr().get()) {
  keepAlive(model.ptr());
  keepAlive(contacts.ptr());
  Blocks blocks{{kAccelerationBlock, model->nv()}};
  for (auto& b : contacts->blocks()) blocks.push_back(b);
  setBlocks(std::move(blocks));
}

std::string DynamicFeasibility::rowLabel(int row) const {
  const auto names = model_.vNames();
  return row >= 0 && row < 6 ? names[static_cast<std::size_t>(row)] : Task::rowLabel(row);
}

void DynamicFeasibility::computeAB() {
  eom_.update();
  A_.leftCols(model_.nv()) = eom_.M().topRows<6>();
  A_.rightCols(contacts_.n()) = -eom_.contactJacobianT().topRows<6>();
  b_ = -eom_.bias().head<6>();
}

}  // namespace mot::tasks::acceleration

#include "mot/constraints/task_to_constraint.h"

#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints {
namespace {
const tasks::Task::Ptr& checked(const tasks::Task::Ptr& t) {
  if (!t) throw std::invalid_argument("TaskToConstraint: null task");
  return t;
}
}  // namespace

TaskToConstraint::TaskToConstraint(tasks::Task::Ptr task, Type type)
    : Constraint("constraint(" + checked(task)->name() + ")", task->n(), task->rows(), false),
      task_{std::move(task)},
      type_(type) {
  if (!task_[0]->blocks().empty()) setBlocks(task_[0]->blocks());
}

std::string TaskToConstraint::rowName(int row) const {
  if (row < 0 || row >= rows()) return Constraint::rowName(row);
  return name() + "[" + task_[0]->rowLabel(row) + "]";
}

void TaskToConstraint::computeConstraint() {
  const tasks::Task& t = *task_[0];
  A_ = t.A();
  switch (type_) {
    case Type::Equality:
      lA_ = t.b();
      uA_ = t.b();
      break;
    case Type::GreaterEqual:
      lA_ = t.b();
      uA_.setConstant(kInf);
      break;
    case Type::LessEqual:
      lA_.setConstant(-kInf);
      uA_ = t.b();
      break;
  }
}

}  // namespace mot::constraints

#pragma once
// TaskToConstraint: a task's rows as hard constraints (what `stack << task` builds):
//
//     Equality:      A x = b          GreaterEqual:  A x ≥ b          LessEqual:  A x ≤ b
//
// with A, b those of the task's last update (its weight does not matter). AutoStack updates the task first.
#include "mot/constraints/constraint.h"

namespace mot::constraints {

class TaskToConstraint : public Constraint {
 public:
  using Ptr = std::shared_ptr<TaskToConstraint>;
  enum class Type { Equality, GreaterEqual, LessEqual };

  explicit TaskToConstraint(tasks::Task::Ptr task, Type type = Type::Equality);

  const std::vector<tasks::Task::Ptr>& childTasks() const override { return task_; }
  Type type() const { return type_; }
  /// "<name>[<the task's row label>]": "constraint(dynamics)[base_z]".
  std::string rowName(int row) const override;

 protected:
  void computeConstraint() override;

 private:
  std::vector<tasks::Task::Ptr> task_;  // exactly one
  Type type_;
};

}  // namespace mot::constraints

#pragma once
// The Math of Tasks: a hierarchy written as an expression (Mingo Hoffman et al., "Robot control for dummies:
// insights and examples using OpenSoT", 2017):
//
//     T1 + T2        soft priority (one level, costs summed; w * T scales a cost)      mot/tasks/aggregated.h
//     T % Rows{…}    a sub-task of some rows (also C % Rows{…})                          mot/tasks/sub_task.h
//     T1 / T2        hard priority: T2 is optimised in the optimum set of T1 (also stacks / stacks)
//     T << C         C local to T's level: it binds that level and the ones below, not the ones above
//     S << C         C global: it binds every level of the stack S (a stack of several levels)
//     S << T         the task T as a global equality constraint (TaskToConstraint)
//     C1 + C2        both constraints (bounds intersect)                                mot/constraints/aggregated.h
//
//     auto stack = ((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits;
//     mot::stack::AutoStack auto_stack(stack);                                          mot/stack/auto_stack.h
//
// `/` binds tighter than `<<`, so `a / b << C` makes C global to the stack (a / b), while `a / (b << C)`
// makes it local to b. A `<<` on a single task gives a Level (local); on a Stack it is global. Adding the
// same constraint twice (same object) keeps one.
//
// Tasks and constraints are held by std::shared_ptr: an expression shares them, nothing is copied, and
// changing a task's reference later acts on every stack that holds it.
#include <type_traits>
#include <vector>

// Every operator of the algebra comes with this header.
#include "mot/constraints/aggregated.h"
#include "mot/constraints/constraint.h"
#include "mot/constraints/sub_constraint.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/sub_task.h"
#include "mot/tasks/task.h"

namespace mot::stack {

/// One priority level: a task and the constraints local to it.
struct Level {
  tasks::Task::Ptr task;
  std::vector<constraints::Constraint::Ptr> constraints;

  /// Adds a local constraint (ignored if this very constraint is already there).
  Level& add(const constraints::Constraint::Ptr& constraint);
};

/// Levels (highest priority first) and global constraints.
class Stack {
 public:
  Stack() = default;
  explicit Stack(const tasks::Task::Ptr& task);
  explicit Stack(Level level);

  const std::vector<Level>& levels() const { return levels_; }
  const std::vector<constraints::Constraint::Ptr>& globalConstraints() const { return global_; }

  /// Appends a lower-priority level.
  Stack& addLevel(Level level);
  /// Appends `other`'s levels below this one's; global constraints are merged (de-duplicated).
  Stack& append(const Stack& other);
  /// Adds a global constraint (ignored if this very constraint is already global).
  Stack& addGlobal(const constraints::Constraint::Ptr& constraint);

 private:
  std::vector<Level> levels_;
  std::vector<constraints::Constraint::Ptr> global_;
};

/// What `/` and AutoStack accept: a task pointer, a Level or a Stack.
template <class T>
concept StackOperand = tasks::TaskPointer<T> || std::same_as<T, Level> || std::same_as<T, Stack>;

/// What `<<` accepts on its right: a constraint, or a task (turned into an equality constraint).
template <class T>
concept ConstraintOperand = constraints::ConstraintPointer<T> || tasks::TaskPointer<T>;

template <StackOperand T>
Stack toStack(const T& x) {
  if constexpr (std::same_as<T, Stack>)
    return x;
  else if constexpr (std::same_as<T, Level>)
    return Stack(x);
  else
    return Stack(tasks::Task::Ptr(x));
}

template <ConstraintOperand T>
constraints::Constraint::Ptr toConstraint(const T& x) {
  if constexpr (constraints::ConstraintPointer<T>)
    return constraints::Constraint::Ptr(x);
  else
    return std::make_shared<constraints::TaskToConstraint>(tasks::Task::Ptr(x));
}

/// Hard priority: every level of `high` above every level of `low`.
template <StackOperand H, StackOperand L>
Stack operator/(const H& high, const L& low) {
  Stack s = toStack(high);
  s.append(toStack(low));
  return s;
}

/// `task << C` / `level << C`: local; `stack << C`: global.
template <class S, ConstraintOperand C>
  requires StackOperand<S>
auto operator<<(const S& s, const C& c) {
  if constexpr (std::same_as<S, Stack>) {
    Stack out = s;
    out.addGlobal(toConstraint(c));
    return out;
  } else if constexpr (std::same_as<S, Level>) {
    Level out = s;
    out.add(toConstraint(c));
    return out;
  } else {
    Level out{tasks::Task::Ptr(s), {}};
    out.add(toConstraint(c));
    return out;
  }
}

}  // namespace mot::stack

// So that argument-dependent lookup finds the operators when both operands are plain task/constraint
// pointers (`t1 / t2`, `t << c`), whose associated namespaces are mot::tasks and mot::constraints.
namespace mot::tasks {
using mot::stack::operator/;
using mot::stack::operator<<;
}  // namespace mot::tasks

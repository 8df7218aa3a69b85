#pragma once
// NodeWalk: every task and constraint reachable from some roots, each once, in post-order (children before
// the composites built from them), with whether each lives on the roots' x or under a Placed node (then on
// that node's own columns: its n, bounds and after-solve hook are the Placed node's business). Internal to
// src/stack: AutoStack walks a stack with it, a Placed node its subtree.
#include <unordered_set>
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/stack/placed.h"
#include "mot/tasks/task.h"

namespace mot::stack::detail {

struct NodeWalk {
  std::unordered_set<const void*> seen;
  std::vector<tasks::Task*> tasks;
  std::vector<constraints::Constraint*> constraints;
  std::vector<char> task_on_x, constraint_on_x;
  bool inner = false;

  void visit(const tasks::Task::Ptr& t) {
    if (!seen.insert(t.get()).second) return;
    const bool was = inner;
    // The one type test of the stack: a Placed node is the stack's own (placed.h), and what it means for the
    // walk (the columns change below it) is the stack's business, not a task's.
    inner = inner || dynamic_cast<const PlacedTask*>(t.get()) != nullptr;
    for (const auto& child : t->children()) visit(child);
    inner = was;
    tasks.push_back(t.get());
    task_on_x.push_back(!inner);
  }
  void visit(const constraints::Constraint::Ptr& c) {
    if (!seen.insert(c.get()).second) return;
    const bool was = inner;
    inner = inner || dynamic_cast<const PlacedConstraint*>(c.get()) != nullptr;  // as for a PlacedTask
    for (const auto& t : c->childTasks()) visit(t);
    for (const auto& child : c->childConstraints()) visit(child);
    inner = was;
    constraints.push_back(c.get());
    constraint_on_x.push_back(!inner);
  }
  /// The nodes on the roots' x: the ones an after-solve hook with that x reaches.
  std::vector<tasks::Task*> tasksOnX() const { return onX(tasks, task_on_x); }
  std::vector<constraints::Constraint*> constraintsOnX() const { return onX(constraints, constraint_on_x); }

 private:
  template <class T>
  static std::vector<T*> onX(const std::vector<T*>& nodes, const std::vector<char>& on_x) {
    std::vector<T*> out;
    for (std::size_t k = 0; k < nodes.size(); ++k)
      if (on_x[k]) out.push_back(nodes[k]);
    return out;
  }
};

}  // namespace mot::stack::detail

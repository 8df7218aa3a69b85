#include "mot/stack/placed.h"

#include <limits>
#include <stdexcept>
#include <unordered_set>

namespace mot::stack {
namespace {

// Every task and constraint under a node, each once: the after-solve hook reaches them with the node's
// own columns of x (AutoStack gives x only to nodes on the whole layout).
void collect(const tasks::Task::Ptr& t, std::unordered_set<const void*>& seen, std::vector<tasks::Task*>& ts,
             std::vector<constraints::Constraint*>& cs);
void collect(const constraints::Constraint::Ptr& c, std::unordered_set<const void*>& seen,
             std::vector<tasks::Task*>& ts, std::vector<constraints::Constraint*>& cs) {
  if (!seen.insert(c.get()).second) return;
  for (const auto& t : c->childTasks()) collect(t, seen, ts, cs);
  for (const auto& child : c->childConstraints()) collect(child, seen, ts, cs);
  cs.push_back(c.get());
}
void collect(const tasks::Task::Ptr& t, std::unordered_set<const void*>& seen, std::vector<tasks::Task*>& ts,
             std::vector<constraints::Constraint*>& cs) {
  if (!seen.insert(t.get()).second) return;
  for (const auto& child : t->children()) collect(child, seen, ts, cs);
  ts.push_back(t.get());
}

}  // namespace

PlacedTask::PlacedTask(tasks::Task::Ptr task, const Layout& layout)
    : Task(task->name(), task->rows(), layout.n(), task->hasLinearTerm()),
      child_{task},
      segments_(layout.segments(task->blocks(), "task '" + task->name() + "'")) {
  composite_ = true;
  setBlocks(layout.blocks());
  local_x_.setZero(task->n());
  std::unordered_set<const void*> seen;
  collect(task, seen, inner_tasks_, inner_constraints_);
}

void PlacedTask::computeAB() {
  const Task& t = *child_[0];
  for (const auto& s : segments_) A_.middleCols(s.global, s.size) = t.A().middleCols(s.local, s.size);
  b_ = t.b();
  if (c_.size() > 0)
    for (const auto& s : segments_) c_.segment(s.global, s.size) = linearScale() * t.c().segment(s.local, s.size);
  composeWeight(t.W());
}

void PlacedTask::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) {
  for (const auto& s : segments_) local_x_.segment(s.local, s.size) = x.segment(s.global, s.size);
  for (tasks::Task* t : inner_tasks_) t->afterSolve(local_x_);
  for (constraints::Constraint* c : inner_constraints_) c->afterSolve(local_x_);
}

PlacedConstraint::PlacedConstraint(constraints::Constraint::Ptr constraint, const Layout& layout)
    : Constraint(constraint->name(), layout.n(), constraint->rows(), constraint->hasBounds()),
      child_{constraint},
      segments_(layout.segments(constraint->blocks(), "constraint '" + constraint->name() + "'")) {
  setBlocks(layout.blocks());
  local_x_.setZero(constraint->n());
  std::unordered_set<const void*> seen;
  collect(constraint, seen, inner_tasks_, inner_constraints_);
}

void PlacedConstraint::computeConstraint() {
  const Constraint& c = *child_[0];
  for (const auto& s : segments_) A_.middleCols(s.global, s.size) = c.A().middleCols(s.local, s.size);
  lA_ = c.lowerA();
  uA_ = c.upperA();
  if (hasBounds()) {
    // The other blocks' columns keep ±∞ from construction (and from deactivation).
    for (const auto& s : segments_) {
      lower_.segment(s.global, s.size) = c.lowerBound().segment(s.local, s.size);
      upper_.segment(s.global, s.size) = c.upperBound().segment(s.local, s.size);
    }
  }
}

void PlacedConstraint::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) {
  for (const auto& s : segments_) local_x_.segment(s.local, s.size) = x.segment(s.global, s.size);
  for (tasks::Task* t : inner_tasks_) t->afterSolve(local_x_);
  for (constraints::Constraint* c : inner_constraints_) c->afterSolve(local_x_);
}

}  // namespace mot::stack

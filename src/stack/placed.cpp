#include "mot/stack/placed.h"

#include <limits>
#include <stdexcept>

#include "node_walk.h"

namespace mot::stack {
SubtreeHook::SubtreeHook(const tasks::Task::Ptr* task, const constraints::Constraint::Ptr* constraint,
                         std::vector<Layout::Segment> segments, int n)
    : segments_(std::move(segments)) {
  local_x_.setZero(n);
  detail::NodeWalk walk;
  if (task) walk.visit(*task);
  if (constraint) walk.visit(*constraint);
  tasks_ = walk.tasksOnX();  // a Placed node further down forwards its own columns in turn
  constraints_ = walk.constraintsOnX();
}

void SubtreeHook::forward(const Eigen::Ref<const Eigen::VectorXd>& x) {
  for (const auto& s : segments_) local_x_.segment(s.local, s.size) = x.segment(s.global, s.size);
  for (tasks::Task* t : tasks_) t->afterSolve(local_x_);
  for (constraints::Constraint* c : constraints_) c->afterSolve(local_x_);
}

PlacedTask::PlacedTask(tasks::Task::Ptr task, const Layout& layout)
    : Task(task->name(), task->rows(), layout.n(), task->hasLinearTerm()),
      child_{task},
      segments_(layout.segments(task->blocks(), "task '" + task->name() + "'")),
      hook_(&task, nullptr, segments_, task->n()) {
  composite_ = true;
  setBlocks(layout.blocks());
}

void PlacedTask::computeAB() {
  const Task& t = *child_[0];
  for (const auto& s : segments_) A_.middleCols(s.global, s.size) = t.A().middleCols(s.local, s.size);
  b_ = t.b();
  if (c_.size() > 0)
    for (const auto& s : segments_) c_.segment(s.global, s.size) = linearScale() * t.c().segment(s.local, s.size);
  composeWeight(t.W());
}

void PlacedTask::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) { hook_.forward(x); }

PlacedConstraint::PlacedConstraint(constraints::Constraint::Ptr constraint, const Layout& layout)
    : Constraint(constraint->name(), layout.n(), constraint->rows(), constraint->hasBounds()),
      child_{constraint},
      segments_(layout.segments(constraint->blocks(), "constraint '" + constraint->name() + "'")),
      hook_(nullptr, &constraint, segments_, constraint->n()) {
  setBlocks(layout.blocks());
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

void PlacedConstraint::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) { hook_.forward(x); }

}  // namespace mot::stack

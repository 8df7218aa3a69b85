#pragma once
// Placed: a task or constraint written on some blocks of x, widened to a layout's whole x
// (mot/stack/layout.h builds them; Layout::place is the way in).
//
//     A_x = [ … A_task[:, block 1] … A_task[:, block 2] … ]   zeros at the columns of the other blocks
//     b, W, rows, names: the task's;  c_x: the task's linear term at the same columns
//     constraint: general rows as A; bounds at the blocks' columns, ±∞ elsewhere
//
// Composite nodes: AutoStack updates the inner task first, then copies its columns (no allocation). The
// after-solve hook reaches everything under the node with the node's own columns of x.
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/stack/layout.h"
#include "mot/tasks/task.h"

namespace mot::stack {

/// The after-solve hook of a Placed node: the node's own columns of x, given to every task and constraint
/// under it that lives on them (a Placed node further down forwards its own columns in turn). No allocation.
class SubtreeHook {
 public:
  /// The subtree of `task` or of `constraint` (one of them non-null), on `n` columns gathered by `segments`.
  SubtreeHook(const tasks::Task::Ptr* task, const constraints::Constraint::Ptr* constraint,
              std::vector<Layout::Segment> segments, int n);
  void forward(const Eigen::Ref<const Eigen::VectorXd>& x);

 private:
  std::vector<Layout::Segment> segments_;
  Eigen::VectorXd local_x_;
  std::vector<tasks::Task*> tasks_;
  std::vector<constraints::Constraint*> constraints_;
};

class PlacedTask : public tasks::Task {
 public:
  PlacedTask(tasks::Task::Ptr task, const Layout& layout);
  const std::vector<tasks::Task::Ptr>& children() const override { return child_; }
  const tasks::Task& inner() const { return *child_[0]; }
  // Introspection (Task): the placed task's, whose rows these are.
  std::string rowLabel(int row) const override { return child_[0]->rowLabel(row); }
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return child_[0]->trackingError(); }
  std::optional<tasks::TrackedPoint> trackedPoint() const override { return child_[0]->trackedPoint(); }
  std::string expression(const std::function<std::string(const tasks::Task&)>& label) const override {
    return label(*child_[0]);
  }
  /// Gives every task and constraint under it its own columns of x (no allocation).
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;

 protected:
  void computeAB() override;

 private:
  std::vector<tasks::Task::Ptr> child_;  // exactly one
  std::vector<Layout::Segment> segments_;
  SubtreeHook hook_;
};

class PlacedConstraint : public constraints::Constraint {
 public:
  PlacedConstraint(constraints::Constraint::Ptr constraint, const Layout& layout);
  const std::vector<constraints::Constraint::Ptr>& childConstraints() const override { return child_; }
  const constraints::Constraint& inner() const { return *child_[0]; }
  std::string rowName(int row) const override { return child_[0]->rowName(row); }
  int rowSubject(int row) const override { return child_[0]->rowSubject(row); }
  int rowSubjects() const override { return child_[0]->rowSubjects(); }
  std::string subjectName(int subject) const override { return child_[0]->subjectName(subject); }
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override;

 protected:
  void computeConstraint() override;

 private:
  std::vector<constraints::Constraint::Ptr> child_;  // exactly one
  std::vector<Layout::Segment> segments_;
  SubtreeHook hook_;
};

}  // namespace mot::stack

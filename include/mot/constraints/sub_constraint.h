#pragma once
// SubConstraint (`C % rows`): a selection of a constraint's rows. Rows are numbered as in OpenSoT, bounds
// first as identity rows, then the general rows:
//
//     row i < n (only if C has bounds):  the bound lower_i ≤ x_i ≤ upper_i is kept (unselected bounds → ±∞)
//     row n_b + j:                       the general row lA_j ≤ A_j x ≤ uA_j is kept
//
// with n_b = n when C has bounds, 0 otherwise. Example: joint limits on the first 7 joints only,
// `joint_limits % Rows{0, …, 6}`.
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/tasks/sub_task.h"  // mot::Rows

namespace mot::constraints {

class SubConstraint : public Constraint {
 public:
  using Ptr = std::shared_ptr<SubConstraint>;

  SubConstraint(Constraint::Ptr constraint, std::vector<int> rows, std::string name = "");

  const std::vector<Constraint::Ptr>& childConstraints() const override { return child_; }
  std::string rowName(int row) const override;
  /// The child's subjects (of the rows kept).
  int rowSubject(int row) const override;
  int rowSubjects() const override { return child_[0]->rowSubjects(); }
  std::string subjectName(int subject) const override { return child_[0]->subjectName(subject); }

 protected:
  void computeConstraint() override;

 private:
  std::vector<Constraint::Ptr> child_;
  std::vector<bool> keep_bound_;   // size n (if bounds)
  std::vector<int> general_rows_;  // indices into the child's A rows
};

template <ConstraintPointer C>
SubConstraint::Ptr operator%(const C& constraint, const std::vector<int>& rows) {
  return std::make_shared<SubConstraint>(Constraint::Ptr(constraint), rows);
}

}  // namespace mot::constraints

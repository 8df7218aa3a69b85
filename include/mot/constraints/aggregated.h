#pragma once
// Aggregated constraint (`C1 + C2`): every constraint holds at once.
//
//     bounds:  lower = max_i lower_i,  upper = min_i upper_i     (intersection; present if any child has bounds)
//     rows:    A = [A_1; A_2; …],  lA = [lA_1; …],  uA = [uA_1; …]
//
// An empty intersection (lower > upper somewhere) is passed on as is: the solver reports it Infeasible.
#include <type_traits>
#include <utility>
#include <vector>

#include "mot/constraints/constraint.h"

namespace mot::constraints {

class Aggregated : public Constraint {
 public:
  using Ptr = std::shared_ptr<Aggregated>;

  /// All on the same n (throws std::invalid_argument otherwise; at least one, none null).
  explicit Aggregated(std::vector<Constraint::Ptr> constraints, std::string name = "");

  const std::vector<Constraint::Ptr>& childConstraints() const override { return constraints_; }
  /// The row's own constraint names it.
  std::string rowName(int row) const override;
  /// The children's subjects, one after the other.
  int rowSubject(int row) const override;
  int rowSubjects() const override;
  std::string subjectName(int subject) const override;

 protected:
  void computeConstraint() override;

 private:
  std::vector<Constraint::Ptr> constraints_;
};

/// Both constraints; a temporary Aggregated operand (held by nobody else) is spliced. The same constraint
/// twice is kept once.
Aggregated::Ptr aggregate(Constraint::Ptr a, Constraint::Ptr b);

template <class L, class R>
  requires ConstraintPointer<std::remove_cvref_t<L>> && ConstraintPointer<std::remove_cvref_t<R>>
Aggregated::Ptr operator+(L&& a, R&& b) {
  return aggregate(Constraint::Ptr(std::forward<L>(a)), Constraint::Ptr(std::forward<R>(b)));
}

}  // namespace mot::constraints

#include "mot/constraints/sub_constraint.h"

#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints {
namespace {
const Constraint::Ptr& checked(const Constraint::Ptr& c) {
  if (!c) throw std::invalid_argument("SubConstraint: null constraint");
  return c;
}

int countGeneral(const Constraint::Ptr& c, const std::vector<int>& rows) {
  const int nb = checked(c)->hasBounds() ? c->n() : 0;
  int count = 0;
  for (int r : rows) {
    if (r < 0 || r >= nb + c->rows())
      throw std::invalid_argument("SubConstraint of '" + c->name() + "': row " + std::to_string(r) +
                                  " out of range [0, " + std::to_string(nb + c->rows()) + ")");
    if (r >= nb) ++count;
  }
  return count;
}

}  // namespace

SubConstraint::SubConstraint(Constraint::Ptr constraint, std::vector<int> rows, std::string name)
    : Constraint(name.empty() ? checked(constraint)->name() + "%rows" : name, checked(constraint)->n(),
                 countGeneral(constraint, rows), constraint->hasBounds()),
      child_{std::move(constraint)} {
  const Constraint& c = *child_[0];
  if (!c.blocks().empty()) setBlocks(c.blocks());
  const int nb = c.hasBounds() ? c.n() : 0;
  keep_bound_.assign(static_cast<std::size_t>(nb), false);
  std::vector<bool> seen(static_cast<std::size_t>(nb + c.rows()), false);
  for (int r : rows) {
    if (seen[static_cast<std::size_t>(r)])
      throw std::invalid_argument("SubConstraint of '" + c.name() + "': row " + std::to_string(r) + " repeated");
    seen[static_cast<std::size_t>(r)] = true;
    if (r < nb)
      keep_bound_[static_cast<std::size_t>(r)] = true;
    else
      general_rows_.push_back(r - nb);
  }
}

void SubConstraint::computeConstraint() {
  const Constraint& c = *child_[0];
  for (int i = 0; i < lower_.size(); ++i) {
    const bool keep = keep_bound_[static_cast<std::size_t>(i)];
    lower_[i] = keep ? c.lowerBound()[i] : -kInf;
    upper_[i] = keep ? c.upperBound()[i] : kInf;
  }
  for (int i = 0; i < rows(); ++i) {
    const int r = general_rows_[static_cast<std::size_t>(i)];
    A_.row(i) = c.A().row(r);
    lA_[i] = c.lowerA()[r];
    uA_[i] = c.upperA()[r];
  }
}

int SubConstraint::rowSubject(int row) const {
  if (row < 0 || row >= static_cast<int>(general_rows_.size())) return -1;
  return child_[0]->rowSubject(general_rows_[static_cast<std::size_t>(row)]);
}

std::string SubConstraint::rowName(int row) const {
  if (row >= 0 && row < static_cast<int>(general_rows_.size())) return child_[0]->rowName(general_rows_[row]);
  return Constraint::rowName(row);
}

}  // namespace mot::constraints

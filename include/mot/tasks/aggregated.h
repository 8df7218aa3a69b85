#pragma once
// Aggregated: soft priority. Several tasks on the same variables summed into one cost:
//
//     A = [A_1; A_2; …],  b = [b_1; b_2; …],  W = S · blkdiag(W_1, W_2, …) · S,  c = s · Σ c_i
//
// where S = W_user^½ is the square root of the aggregated task's own weight (identity by default) and s the
// scalar weight (1 for a matrix weight): ½‖A x − b‖²_W = Σ_i ½‖A_i x − b_i‖²_{W_i} for the default weight.
//
// Operators (Math of Tasks):   T1 + T2        → Aggregated{T1, T2}
//                              w * T          → Aggregated{T} of weight w (scales T's cost; T itself untouched)
// Tasks are shared, not copied: an Aggregated reads its children's A, b, W after they are updated.
// `T1 + T2 + T3` gives one flat Aggregated of three: a temporary Aggregated (not held by anyone else, unit
// weight, active, unmasked) is flattened; a named one is kept as a child, so changing it later still acts.
#include <type_traits>
#include <utility>
#include <vector>

#include "mot/tasks/task.h"

namespace mot::tasks {

class Aggregated : public Task {
 public:
  using Ptr = std::shared_ptr<Aggregated>;

  /// All tasks must have the same number of variables (throws std::invalid_argument otherwise; none empty).
  explicit Aggregated(std::vector<Task::Ptr> tasks, std::string name = "");

  const std::vector<Task::Ptr>& children() const override { return tasks_; }
  /// "<child>.<its row's label>".
  std::string rowLabel(int row) const override;
  /// "a + b + …", or "w * a" for one weighted task (scale()).
  std::string expression(const std::function<std::string(const Task&)>& label) const override;

  /// True when `+` may splice this Aggregated's children into a new one instead of nesting it.
  bool isFlattenable() const;

 protected:
  void computeAB() override;

 private:
  std::vector<Task::Ptr> tasks_;
  Eigen::MatrixXd inner_weight_;  // blkdiag(W_i), rebuilt each cycle (children's weights may change)
};

/// Soft priority: the sum of the two costs.
/// An operand held by nobody else (use_count 1) that is a flattenable Aggregated is spliced.
Aggregated::Ptr aggregate(Task::Ptr a, Task::Ptr b);
/// The sum of every operand's cost, spliced alike, built once: a sum of n terms costs time linear in its
/// size (folding `+` builds n − 1 growing Aggregated, each sizing its rows x rows weights: cubic).
Aggregated::Ptr aggregate(std::vector<Task::Ptr> operands);
/// A weighted view of `task` (weight w ≥ 0): its cost is scaled by w; `task` itself is not changed.
Aggregated::Ptr scale(double w, const Task::Ptr& task);

// Forwarding references: a temporary operand is moved, so aggregate() can tell it is not shared.
template <class L, class R>
  requires TaskPointer<std::remove_cvref_t<L>> && TaskPointer<std::remove_cvref_t<R>>
Aggregated::Ptr operator+(L&& a, R&& b) {
  return aggregate(Task::Ptr(std::forward<L>(a)), Task::Ptr(std::forward<R>(b)));
}
template <TaskPointer T>
Aggregated::Ptr operator*(double w, const T& task) {
  return scale(w, Task::Ptr(task));
}

}  // namespace mot::tasks

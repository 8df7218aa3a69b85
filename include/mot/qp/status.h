#pragma once
// What a solve reports: the QP engine's statuses, which the hierarchical solvers (mot/solvers) report too
// (solvers::Status is this type). On anything but Optimal a solver keeps its last good solution.
namespace mot::qp {

enum class Status {
  Optimal,
  Infeasible,       ///< constraints (or higher levels' optima) cannot be met
  IterationLimit,   ///< the active-set iteration cap was reached
  NumericalFailure, ///< a factorisation broke down (e.g. not positive definite after regularisation)
  InvalidProblem,   ///< sizes do not match the ones the solver was built for, or NaN/Inf in the data
  Unbounded,        ///< the objective decreases without bound on the feasible set (H only semi-definite)
};
/// The number of Status values (per-status counters are this long).
inline constexpr int kStatusCount = 6;
static_assert(static_cast<int>(Status::Unbounded) + 1 == kStatusCount, "kStatusCount: one past the last Status");

const char* toString(Status status);

}  // namespace mot::qp

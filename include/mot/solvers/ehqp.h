#pragma once
// eHQP: the equality-only hierarchy by the classical recursion (eq. (8) of Mingo Hoffman et al.,
// "Robot control for dummies", and OpenSoT), highest priority first:
//
//   x_i = x_{i−1} + (Ã_i P_{i−1})^# (b̃_i − Ã_i x_{i−1}),    P_i = P_{i−1} − (Ã_i P_{i−1})^# (Ã_i P_{i−1}),
//   Ã_i = W_i^{1/2} A_i,  b̃_i = W_i^{1/2} b_i,  x_0 = 0,  P_0 = I.
//
// The projector is kept as an orthonormal basis, P_i = Z_i Z_iᵀ, so (Ã_i P)^# = Z (Ã_i Z)^#. The
// pseudo-inverse is a truncated, optionally damped one, from a rank-revealing QR of (Ã_i Z)ᵀ followed
// by a QR of the triangular factor (no normal equations, no SVD):
//   * truncation: directions whose QR pivot is below EhqpOptions::rank_tolerance (1e-9) times
//     ‖W_i^{1/2}‖‖A_i‖_F (the level's own scale, before projection) are treated as singular — they
//     are neither used nor frozen, so a task repeating a higher one has rank 0 in the recursion;
//   * damping: EhqpOptions::damping = μ (default 0) replaces the least-squares step of a level by
//     argmin ‖Ã_i Z y − r‖² + μ²‖y‖² over the retained directions; μ = 0 gives the exact
//     minimum-norm solution (e.g. rows [1 1 1; 0 1 1], b = (6, 5) → (1, 2.5, 2.5)).
// A level's freedom is frozen only along its retained directions, so lower levels keep everything else.
//
// Inequality constraints, bounds and the linear terms c_i are ignored (that is what iHQP is for): init()
// says so once per process (mot/common/warnings.h) when the problem has any, and counts them.
// Equality constraints —
// rows with lower = upper, global or local to any level — are honoured as one extra level above all
// tasks (unweighted, same recursion).
//
// Statuses: Optimal; InvalidProblem (shape differs from init(), NaN, W not PSD); NumericalFailure if
// the result is not finite. On failure x and solution() keep the last good solution.
// Memory: init(problem) sizes every workspace; solve() does not allocate afterwards.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mot/qp/pivoted_qr.h"
#include "mot/solvers/hierarchical_solver.h"
#include "mot/solvers/problem.h"

namespace mot::solvers {

namespace detail {
class WeightRoot;
class SparseProduct;
}

struct EhqpOptions {
  double rank_tolerance = 1e-9;  ///< truncation: pivots ≤ tol·‖W^{1/2}‖‖A_i‖_F are zero
  double damping = 0.0;          ///< μ of the damped least-squares step (0 = exact pseudo-inverse)
};

class Ehqp final : public HierarchicalSolver {
 public:
  Ehqp();
  explicit Ehqp(const Problem& problem, const EhqpOptions& options = {});
  ~Ehqp() override;
  Ehqp(Ehqp&&) noexcept;
  Ehqp& operator=(Ehqp&&) noexcept;

  const char* name() const override { return "eHQP"; }
  void init(const Problem& problem) override;
  Status solve(const Problem& problem, Eigen::VectorXd& x) override;

  const Eigen::VectorXd& solution() const override { return solution_; }
  EhqpOptions& options() { return options_; }
  const EhqpOptions& options() const { return options_; }
  /// Free dimension left after each task level in the last solve.
  const std::vector<int>& freedom() const override { return freedom_; }
  /// eHQP has no level that can fail on its own: −1 always (a failed solve is InvalidProblem or
  /// NumericalFailure of the whole recursion).
  int failedLevel() const override { return -1; }
  /// Every level, when the last solve was Optimal.
  bool levelSolved(int level) const override {
    return last_ == Status::Optimal && level >= 0 && level < static_cast<int>(level_rows_.size());
  }
  /// What init() found the recursion ignores: inequality rows (lower ≠ upper), and variables with a bound.
  int ignoredInequalityRows() const { return ignored_rows_; }
  int ignoredBounds() const { return ignored_bounds_; }
  /// The last good solution: eHQP has no partial answer.
  const Eigen::VectorXd& levelStart() const override { return solution_; }

 private:
  void warnIgnored(const Problem& problem);
  int ignored_rows_ = 0, ignored_bounds_ = 0;
  // One level of the recursion with M = Ã Z (r × k) and target t = b̃ − Ã x̄.
  // freeze: also form the basis left for the levels below (not needed after the last one).
  void step(int r, double scale, bool freeze);
  Status solveLevels(const Problem& problem, Eigen::VectorXd& x);
  bool shapeMatches(const Problem& problem) const;

  EhqpOptions options_;
  int n_ = 0, k_ = 0, rows_cap_ = 0, equality_cap_ = 0;
  Blocks blocks_;  // the layout of x it was built for
  bool identity_ = true;
  std::vector<int> level_rows_, level_constraint_rows_;
  int global_rows_ = 0;
  std::vector<detail::WeightRoot> weights_;
  qp::PivotedQr qr_, qr_ls_;
  Eigen::MatrixXd Z_, Zs_, N_, M_, S_, AZ_;  // Zs_, N_: room for the next Z
  std::unique_ptr<detail::SparseProduct> sparse_;
  Eigen::VectorXd xbar_, t_, tw_, rhs_, y_, work_, solution_;
  std::vector<int> freedom_;
  Status last_ = Status::InvalidProblem;  // of the last solve (none yet: nothing solved)
};

}  // namespace mot::solvers

#pragma once
// iHQP: a cascade of QPs with inequality constraints (eq. (9) of Mingo Hoffman et al., "Robot control
// for dummies", and OpenSoT), highest priority first. Level i solves
//
//   x_i* = argmin_x  ½‖A_i x − b_i‖²_{W_i} + c_iᵀx + ½λ‖x‖²
//          s.t.  lC_j ≤ C_j x ≤ uC_j   for j ≤ i   (local constraints of this level and the ones above)
//                lC_g ≤ C_g x ≤ uC_g               (global constraints)
//                l ≤ x ≤ u                          (bounds)
//                A_j x = A_j x_j*      for j < i   (every higher level stays at its optimum)
//
// λ = IhqpOptions::regularization (one value for the whole solver, default 1e-8) makes every level
// strictly convex, so x_i* is unique; the minimum-norm choice among the hierarchy's optima is then made
// exactly by a last stage (IhqpOptions::least_norm), not left to λ. Every level's QP certifies its Optimal
// on its real problem (qp/solver.h). λ = 0 (or a
// denormal λ) is accepted: a level whose reduced Hessian MᵀM is then singular returns NumericalFailure,
// and on a first solve there is no solution yet (every consumer handles that: AutoStack::afterSolve gives
// the safe fallback, `mot solve` and `mot run` report no wrenches).
//
// The higher-level equalities are not added as rows. The set {x : A_j x = A_j x_j*, j < i} is the
// affine space x_{i−1}* + range(Z_{i−1}), Z an orthonormal basis of the null space of the stacked
// W_j^{1/2} A_j; level i is solved in the reduced variable y (x = x_{i−1}* + Z y):
//
//   min_y ½ yᵀ(MᵀM + λI)y + (Mᵀe + Zᵀc + λZᵀx_{i−1}*)ᵀy,   M = W^{1/2} A_i Z,  e = W^{1/2}(A_i x_{i−1}* − b_i)
//   s.t.  lC − C x_{i−1}* ≤ C Z y ≤ uC − C x_{i−1}*,   l − x_{i−1}* ≤ Z y ≤ u − x_{i−1}*  (rows once Z ≠ I)
//
// then Z_i = Z_{i−1} N_i with N_i an orthonormal null-space basis of M, from a rank-revealing QR of Mᵀ
// (PivotedQr, complete; pivots ≤ IhqpOptions::rank_tolerance · ‖W^{1/2}‖‖A_i‖_F count as zero). Why this avoids spurious
// infeasibility: a rank-deficient A_j, or A_j repeating rows of a level above, only contributes its
// numerically independent directions to the basis, so the fixed part never has dependent (and,
// through rounding, contradictory) equality rows; and the constraints that blocked level j are still
// satisfied by x_{i−1}*, so each level's QP is feasible whenever the constraints are. Each level's QP is
// also smaller (k_i = n − rank of the levels above), which is where most of the speed comes from.
// Inequality constraints stay rows at every level; their activity may change between levels. Rows a
// level inherits from above (global, higher local, bounds) have their shifted sides widened to
// contain y = 0: x_{i−1}* met them only to the QP's feasibility tolerance (1e-9), and a row whose
// direction is frozen could otherwise turn that slip into a spurious Infeasible.
//
// Where the time goes, and what keeps it small (one squat cycle on COMAN: 4 levels, 35 variables):
//   - a level's QP keeps H = MᵀM + λI in least-squares form (qp::Solver::solveLeastSquares): the QR of
//     Mᵀ replaces forming and factoring H, and the same QR gives N_i. A level with at least as many
//     rows as freedom (a posture at the bottom) forms its k x k H instead, which is then the smaller.
//   - the QR leaves out the variables M does not touch (a foot task: the arms), so its reflectors are
//     as long as the task is wide, and N_i's other columns are unit vectors;
//   - Z_i is formed the cheapest of two ways (reflectors applied to Z, or N_i first and one product);
//   - A_i Z uses only A_i's nonzeros when A_i is mostly zero (a wrist, a posture);
//   - bounds that are a level's only rows are passed as Z itself (no copy);
//   - a QP whose unconstrained or warm optimum meets every row never forms its J (see qp/solver.h).
//
// Statuses: Optimal; Infeasible (the constraints of some level, with the higher optima, are
// empty — failedLevel() tells which); IterationLimit and NumericalFailure from a level's QP;
// InvalidProblem (sizes differ from init(), NaN, W not PSD). On anything but Optimal, x and
// solution() keep the last good solution.
//
// Memory: init(problem) sizes every workspace (one qp::Solver per level, so each level warm-starts
// from its own previous active set); solve() does not allocate afterwards.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mot/qp/pivoted_qr.h"
#include "mot/qp/solver.h"
#include "mot/solvers/hierarchical_solver.h"
#include "mot/solvers/problem.h"

namespace mot::solvers {

namespace detail {
class WeightRoot;
class SparseProduct;
}

struct IhqpOptions {
  double regularization = 1e-8;   ///< λ in ½λ‖x‖², every level
  double rank_tolerance = 1e-9;   ///< rank decision: pivots ≤ tol·‖W^{1/2}‖‖A_i‖_F are zero
  /// After the last level, the least-norm point among the hierarchy's optima (a QP in what the levels left
  /// free, H = I, every constraint kept). λ alone picks it only approximately: at λ = 1e-12 the level's QP
  /// resolves its tie directions no better than tolerance/λ, and mirror-symmetric force problems came out
  /// 2e-4 (relative) asymmetric. Costs one more QP when freedom remains. Skipped when the last level has at
  /// least as many rows as the freedom it gets (a posture at the bottom): it fixes what is left when of full
  /// rank, and its rank would need a QR that the cycle otherwise skips.
  bool least_norm = true;
  /// Each level's QP (warm start, iteration cap, tolerances): the engine's own defaults, so that passing
  /// qp::Settings{} changes nothing. A level's factor gets max(λ, ε) (qp/settings.h): with the default λ
  /// it is exactly λ; a λ below ε gets ε, whose bias the engine's proximal passes remove.
  qp::Settings qp;
};

class Ihqp final : public HierarchicalSolver {
 public:
  Ihqp();
  explicit Ihqp(const Problem& problem, const IhqpOptions& options = {});
  ~Ihqp() override;
  Ihqp(Ihqp&&) noexcept;
  Ihqp& operator=(Ihqp&&) noexcept;

  /// Sizes every workspace for this problem's shape (n, rows of every level and constraint block).
  const char* name() const override { return "iHQP"; }
  void init(const Problem& problem) override;
  /// One control cycle. x is resized to n only if it has another size.
  Status solve(const Problem& problem, Eigen::VectorXd& x) override;

  const Eigen::VectorXd& solution() const override { return solution_; }
  IhqpOptions& options() { return options_; }
  const IhqpOptions& options() const { return options_; }
  /// Active-set iterations of the last solve, summed over levels.
  int iterations() const { return iterations_; }
  /// The level whose QP failed in the last solve, −1 if none.
  int failedLevel() const override { return failed_level_; }
  /// The point the levels above the failed one reached (x̄, the last solve; the whole answer when none
  /// failed): a failed level's higher optima are A_j x = A_j x̄, j < failedLevel().
  const Eigen::VectorXd& levelStart() const override { return xbar_; }
  /// The reduced dimension left after each level (n − rank of the levels up to it), last solve.
  const std::vector<int>& freedom() const override { return freedom_; }
  /// The QP of a level (its multipliers, active set, iterations), in the level's reduced variables.
  const qp::Solver& levelSolver(int level) const { return qps_[level]; }
  /// Whether `level` was solved (to Optimal) in the last solve: false for the levels from a failed one on.
  bool levelSolved(int level) const override {
    return level >= 0 && level < static_cast<int>(solved_.size()) && solved_[static_cast<std::size_t>(level)] != 0;
  }
  /// Rows of levelMultipliers(level): the global rows, then the local constraints of levels 0…level.
  bool hasMultipliers() const override { return true; }
  int levelMultiplierRows(int level) const override;
  /// The multipliers of `level`'s QP at the last solve, on the problem's own rows: `rows` (size
  /// levelMultiplierRows(level), in that order) and `bounds` (size n; zeros when the problem has none).
  /// Sign as qp::Solver: ≥ 0 where a row or bound is at its upper side, ≤ 0 at its lower side, 0 when
  /// inactive. A row's multiplier is its price in that level's cost (the level's optimum would drop by about
  /// |y|·δ if the side moved outward by δ). False, outputs untouched, when the level was not solved
  /// (levelSolved) or the sizes are wrong. Allocation-free.
  bool levelMultipliers(int level, Eigen::Ref<Eigen::VectorXd> rows, Eigen::Ref<Eigen::VectorXd> bounds) const override;

 private:
  bool shapeMatches(const Problem& problem) const;
  bool dataValid(const Problem& problem) const;
  // solve()'s phases, one level at a time (ihqp.cpp says what each does).
  struct LevelRows {
    int rows = 0;              // constraint rows in C_, lo_, hi_
    Eigen::Index bounds = 0;   // bounds in lb_, ub_ (n while Z = I, else 0)
    bool bounds_only = false;  // the rows are the bounds alone, as Z y: Z_ is the row block
  };
  bool reduceTask(const Level& level, int i, int k, bool identity);
  void formCost(const Level* level, int i, int r, int k, bool identity, bool form_h);
  LevelRows constraintRows(const Problem& problem, int i, int k, bool identity);

  IhqpOptions options_;
  int n_ = 0;
  Blocks blocks_;  // the layout of x it was built for
  std::vector<int> level_rows_, level_constraint_rows_;
  int global_rows_ = 0, max_level_rows_ = 0, total_constraint_rows_ = 0;
  bool bounds_ = false;

  std::vector<qp::Solver> qps_;
  std::vector<detail::WeightRoot> weights_;
  Eigen::MatrixXd Z_, Zs_, N_, AZ_, M_, H_, C_;  // Zs_, N_: room for the next Z
  qp::PivotedQr qr_;  // a level's QR of Mᵀ when its QP had H formed
  std::unique_ptr<detail::SparseProduct> sparse_;
  Eigen::VectorXd xbar_, e_, ew_, g_, lo_, hi_, lb_, ub_, work_, solution_;
  std::vector<int> freedom_;
  std::vector<char> solved_, identity_;  // per level, last solve: solved to Optimal; Z = I (bounds were bounds)
  int iterations_ = 0, failed_level_ = -1;
};

}  // namespace mot::solvers

#pragma once
// Dense convex QP by the Goldfarb–Idnani dual active-set method.
//
//   min_x  ½ xᵀHx + gᵀx   s.t.  l ≤ x ≤ u,   lA ≤ A x ≤ uA
//
// H is n x n symmetric positive semi-definite (only its lower triangle is read). A is m x n.
// Every row and bound is two-sided, ±infinity marks a missing side, lower = upper makes an equality.
// l and u may be empty (no bounds).
//
// Multipliers are returned in the convention
//   H x + g + Aᵀ y + z = 0,
//   y_i ≥ 0 only where row i is at its upper side, y_i ≤ 0 only where it is at its lower side
//   (free sign on equalities), and likewise z for the bounds.
//
// What Optimal certifies (Settings): every side within feasibility_tolerance·max(1, |side|), active ones
// included; ‖Hx + g + Aᵀy + z‖∞ ≤ optimality_tolerance·max(1, ‖Hx‖∞, ‖g‖∞, ‖Aᵀy + z‖∞); multipliers of the
// right sign and only on sides that hold with equality. Settings::absolute_tolerances judges the same
// residuals, and the duality gap, unscaled (as the qpbenchmark suite does). The check is made on the
// answer, after the method, on every side of every solve (no fast path), so that no bookkeeping of the
// method can make it pass.
//
// The factored H is H + εI (Settings::regularization; in least-squares form μ = max(λ, ε)): the dual method
// needs a positive definite factor. ε is not part of the problem: proximal passes re-solve with g − εx_k
// (same factors, from the last active set) until the real problem's check passes, since the real dual
// residual of a pass is ε(x_k − x_{k+1}). A pass also re-runs the final refinement from the kept active set,
// which is what mends an answer whose active rows refinement left off (λ = 1e-12 on forces of 100 N made
// one 7.6e-4 N off a friction cone). Control problems (ε‖x‖ below the tolerance) need no pass; a pass that
// keeps the active set costs a back-substitution.
//
// Method: Goldfarb & Idnani (1983). The Cholesky factor H = LLᵀ gives J = L⁻ᵀ; the active normals N are
// kept as JᵀN = Q[R; 0] with J ← JQ updated by a Householder reflector when a row enters and by Givens
// rotations when one leaves, so an iteration costs O(n²) plus O(mn) to find the most violated row. Equalities enter first; an equality
// linearly dependent on earlier ones is skipped if consistent and makes the problem Infeasible if not.
// At convergence the KKT system of the final active set is polished by iterative refinement with the
// same factors (up to 4 steps): the dual method's x = Jy loses about cond(H)·eps, which matters when
// H is only semi-definite (then ‖J‖ ~ ε^{-1/2}); refinement recovers 1e-12-level KKT residuals.
// Warm start re-enters the previous active rows (same n and m) as a block (a Householder QR of L⁻¹N
// for the equalities and warm rows, J = L⁻ᵀQ left implicit and formed only if a dual step or a drop is
// needed: a warm start that is still optimal costs a Cholesky and that QR), drops those whose
// multipliers come out negative, and continues the dual iterations from there: the answer is the same
// as a cold start, usually in far fewer iterations. If H (lower triangle), A, ε and the dependency
// tolerance are bitwise those of the last Optimal solve (and the equality pattern too), its final factors
// and active set are reused as they are: no Cholesky, no re-entry, only x and u recomputed.
//
// Least-squares form (solveLeastSquares): H = MᵀM + λI given by M (r x n, any r) and λ ≥ 0, the shape of
// every hierarchical level. Then no n x n Cholesky is formed: MᵀP = Q[R; 0] (PivotedQr, complete) and
// L_r L_rᵀ = RRᵀ + μI (μ = max(λ, ε), an r x r or n x n factor, whichever is smaller) give
// H = Q·diag(RRᵀ + μI, μI)·Qᵀ and the starting J = Q·diag(L_r⁻ᵀ, μ^{-1/2}I); x = −H⁻¹g costs a few
// reflector sweeps when nothing is active. When a dual step needs J, it is formed from Q and the warm
// block's stored reflectors (J₀ is orthogonal but for the r x r triangle, so the rows need not enter
// again). The QR stays readable (leastSquaresQr()), so a cascade reuses it for the null space of M.
// The method, statuses and guarantees are otherwise the same. A cold start without equalities forms
// no J until its first dual step, in either form.
//
// Statuses (mot::qp::Status): Optimal (the check above passed); Infeasible (l > u, contradictory
// equalities, or the dual becomes unbounded along a ray the engine checks as a Farkas proof, readable with
// hasInfeasibilityCertificate(): the proof bounds the norm of any x meeting the sides, so a problem whose
// only feasible points are beyond double precision's reach, ‖x‖ ~ 1e14, is Infeasible; a ray that fails the
// check is NumericalFailure); Unbounded (the proximal passes drift without shrinking: the
// objective decreases along a direction of zero curvature); IterationLimit (Settings::max_iterations
// active-set changes); NumericalFailure (H + εI not positive definite even with ε grown to H's rounding, see
// Settings::regularization, or the answer still fails the check
// after Settings::max_proximal_passes); InvalidProblem (mismatched sizes, NaN). On anything but Optimal the
// previous solution, multipliers and active set are kept. solve() never throws.
//
// Memory: resize(n, m) (or the first solve) allocates for up to n variables and m rows; later solves
// with n' ≤ n, m' ≤ m do not touch the heap. Inputs are Eigen::Ref, so blocks of bigger matrices pass
// without copies.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mot/qp/pivoted_qr.h"
#include "mot/qp/settings.h"
#include "mot/qp/status.h"

namespace mot::qp {

// Status: mot/qp/status.h (solvers::Status is the same type).

/// Which side of a bound or row is in the active set.
enum class Activity : std::int8_t { Inactive = 0, Lower = 1, Upper = 2, Equality = 3 };

class Solver {
 public:
  Solver() = default;
  explicit Solver(int n, int m, const Settings& settings = {});

  /// Reserves room for up to n variables, m general rows and (least-squares form) M with up to
  /// ls_rows rows; forgets the warm start.
  void resize(int n, int m, int ls_rows = 0);
  Settings& settings() { return settings_; }
  const Settings& settings() const { return settings_; }
  /// The next solve starts cold (once).
  void resetWarmStart() { have_warm_ = false; }

  Status solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lA,
               const Eigen::Ref<const Eigen::VectorXd>& uA, const Eigen::Ref<const Eigen::VectorXd>& l,
               const Eigen::Ref<const Eigen::VectorXd>& u);
  /// Bounds only.
  Status solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
               const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u);
  /// The same problem with H = MᵀM + λI (M is r x n, λ ≥ 0 finite; the factor carries μ = max(λ, ε), see above).
  Status solveLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& M, double lambda,
                           const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& A,
                           const Eigen::Ref<const Eigen::VectorXd>& lA, const Eigen::Ref<const Eigen::VectorXd>& uA,
                           const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u);
  Status solveLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& M, double lambda,
                           const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::VectorXd>& l,
                           const Eigen::Ref<const Eigen::VectorXd>& u);
  /// After a least-squares solve (Optimal or not, once the factor was formed): the complete QR of Mᵀ.
  const PivotedQr& leastSquaresQr() const { return lsqr_; }

  /// Results of the last Optimal solve (sizes n and m of that solve).
  Eigen::Ref<const Eigen::VectorXd> solution() const { return x_out_.head(n_out_); }
  Eigen::Ref<const Eigen::VectorXd> rowMultipliers() const { return y_out_.head(m_out_); }    ///< y
  Eigen::Ref<const Eigen::VectorXd> boundMultipliers() const { return z_out_.head(n_out_); }  ///< z
  double objective() const { return objective_; }  ///< ½xᵀHx + gᵀx at the solution (the real H)
  const Activity* rowActivity() const { return activity_.data() + n_cap_; }  ///< m entries
  const Activity* boundActivity() const { return activity_.data(); }         ///< n entries
  int activeCount() const { return active_out_; }
  /// Iterations of the last solve, whatever its status: dual steps (each adds or drops one row) plus
  /// warm rows dropped for a wrong-sign multiplier; the initial block of equalities and warm rows,
  /// entered without a step, is not counted.
  int iterations() const { return iterations_; }
  /// Proximal passes of the last solve (0: the first answer already passed the real problem's check).
  int proximalPasses() const { return passes_; }

  /// After an Infeasible solve, its proof when the dual method found one (false for crossed sides, and for an
  /// equality row inconsistent with the others found before the iterations): Farkas multipliers y (m) and
  /// z (n) with Aᵀy + z = 0 to rounding and a negative support
  ///     Σᵢ (yᵢ > 0 ? yᵢ uAᵢ : yᵢ lAᵢ) + Σⱼ (zⱼ > 0 ? zⱼ uⱼ : zⱼ lⱼ) < 0,
  /// so no x meets the sides: 0 = (Aᵀy + z)ᵀx ≤ the support. With w = Aᵀy + z as computed, any x that does
  /// has ‖x‖₁ ≥ −support / ‖w‖∞: the engine checks the proof before it answers Infeasible (else
  /// NumericalFailure), and a caller can check it on its own data.
  bool hasInfeasibilityCertificate() const { return certificate_; }
  Eigen::Ref<const Eigen::VectorXd> infeasibilityRows() const { return farkas_y_.head(m_); }    ///< y
  Eigen::Ref<const Eigen::VectorXd> infeasibilityBounds() const { return farkas_z_.head(n_); }  ///< z
  Status status() const { return status_; }

 private:
  // Constraint id: 2·j + side, j < n_cap_ a bound, j ≥ n_cap_ a row j − n_cap_; side 0 = lower/equality,
  // side 1 = upper. Side s stands for σ aᵀx ≥ σ b with σ = +1 (lower) or −1 (upper).
  struct Data;
  Status solveImpl(const Eigen::Ref<const Eigen::MatrixXd>& H, bool least_squares,
                   const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& A,
                   const Eigen::Ref<const Eigen::VectorXd>& lA, const Eigen::Ref<const Eigen::VectorXd>& uA,
                   const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u);
  Status run(const Data& data);
  // run()'s phases (solver.cpp says what each does).
  bool canReuseFactors(const Data& data, bool warm) const;
  Status enterEqualities(const Data& data, bool warm);
  bool tryAdd(const Data& data, int id);
  Status startingPair(const Data& data);
  bool impliedByActive(const Data& data, double b, bool at_least) const;
  bool inconsistent(const Data& data, double scale_with_x);
  int mostViolated(const Data& data);
  Status addViolated(const Data& data, int p, int& rescues);
  bool farkasProof(const Data& data, int p);  // fills the certificate of a dual-unbounded step on side p
  bool prepareFactor(const Data& data);  // Cholesky only; J is formed on demand (materializeJ)
  bool materializeJ(const Data& data, bool* changed);
  bool addActiveBlock(const Data& data, int id, double dep_tol);
  void applyJt(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out);  // out = Jᵀv
  void applyJ(Eigen::Ref<Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> out);                // out = Jy (y destroyed)
  void applyJ0t(Eigen::Ref<Eigen::VectorXd> v) const;  // v ← J₀ᵀv, J₀ the J before any row enters
  void applyBlockReflector(int k, Eigen::Ref<Eigen::VectorXd> v) const;  // v ← H_k v (implicit J's reflectors)
  void applyJ0(Eigen::Ref<Eigen::VectorXd> y) const;   // y ← J₀y
  void computeD(const Data& data, int id);
  double normalDot(const Data& data, int id, const Eigen::Ref<const Eigen::VectorXd>& v) const;
  void addNormalTo(const Data& data, int id, double alpha, Eigen::Ref<Eigen::VectorXd> v) const;
  double rhs(const Data& data, int id) const;
  bool addActive(int id);
  void rotateColumns(int a, int b, double c, double s);
  void removeActive(int position);
  void primalDualFromFactor(const Data& data);
  double refine(const Data& data);  // returns the scaled KKT residual before the correction
  void multiplyH(const Data& data, const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out);
  void storeResults(const Data& data);
  void keepFactor(const Data& data);
  Status proximalPasses(const Data& data);
  bool finalCheck(const Data& data);

  Settings settings_;
  int n_cap_ = 0, m_cap_ = 0;
  int n_ = 0, m_ = 0;        // sizes of the current solve
  int q_ = 0, me_ = 0;       // active rows, of which the first me_ are equalities
  Eigen::MatrixXd L_, J_, R_, At_;  // At_ = Aᵀ, so that a row is a contiguous column
  Eigen::VectorXd row_abs_;         // Σ_i |a_ji| per row of At_: the scale of a_jᵀx's rounding
  // Until J is needed (a dual step or a drop), J = L⁻ᵀQ is kept implicit: Q = H₀…H_{q−1}, reflector k
  // stored below the diagonal of V_'s column k (unit leading entry implied), its τ in tau_.
  Eigen::MatrixXd V_;
  Eigen::VectorXd tau_, jw_, jt_;
  bool j_ready_ = false;
  int skipped_count_ = 0;
  // Factor reuse: Hc_ = the lower triangle of the last Optimal solve's H, or its M (its A is still in At_).
  Eigen::MatrixXd Hc_;
  bool factor_valid_ = false, same_factor_inputs_ = false, factor_ls_ = false;
  double factor_eps_ = 0.0, factor_dep_tol_ = 0.0, factor_lambda_ = 0.0;
  int factor_rows_ = 0;
  // Least-squares form: the QR of Mᵀ, L_r in L_'s top-left p x p corner, μ and μ^{-1/2}.
  bool ls_ = false;
  PivotedQr lsqr_;
  Eigen::MatrixXd rf_;
  Eigen::VectorXd mv_;
  int ls_rows_cap_ = 0, ls_p_ = 0;
  double ls_lambda_ = 0.0, ls_mu_ = 0.0, ls_scale_ = 1.0;
  Eigen::VectorXd x_, d_, z_, r_, u_, work_, rd_, s_, hv_, hw_;
  // Proximal passes: shift_ = ε (the factored curvature beyond the real H), g − εx_k, x_k.
  double shift_ = 0.0;
  Eigen::VectorXd gk_, xk_;
  bool in_pass_ = false;
  int passes_ = 0;
  std::vector<int> active_, warm_, skipped_;
  std::vector<std::int8_t> state_;  // per constraint j: 0 free, 1 lower active, 2 upper active, 3 equality

  // Outputs and warm start.
  Eigen::VectorXd x_out_, y_out_, z_out_;
  Eigen::VectorXd farkas_y_, farkas_z_;  // the proof of the last Infeasible (certificate_)
  bool certificate_ = false;
  std::vector<Activity> activity_;
  int n_out_ = 0, m_out_ = 0, active_out_ = 0;
  double objective_ = 0.0;
  int iterations_ = 0;
  Status status_ = Status::InvalidProblem;
  bool have_warm_ = false;
  int warm_n_ = -1, warm_m_ = -1, warm_bounds_ = -1;
  int warm_count_ = 0;
};

}  // namespace mot::qp

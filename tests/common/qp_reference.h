#pragma once
// Test-side references for the QP engine and the hierarchical solvers: a random dense QP generator,
// an independent KKT checker (never trusts the solver's own bookkeeping), and ALGLIB's minqp.
#include <Eigen/Core>
#include <random>

namespace mot::testing {

/// min ½xᵀHx + gᵀx  s.t.  l ≤ x ≤ u (empty = none), lA ≤ A x ≤ uA.
struct DenseQp {
  Eigen::MatrixXd H, A;
  Eigen::VectorXd g, lA, uA, l, u;
  int n() const { return static_cast<int>(H.rows()); }
  int m() const { return static_cast<int>(A.rows()); }
};

/// A rows × cols matrix of standard normal entries, filled column by column (one stream for every generator).
Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols);

enum class QpKind { EqualityOnly, Inequality, BoundsOnly, Degenerate, RankDeficient, Duplicated, Mixed };
inline constexpr QpKind kAllQpKinds[] = {QpKind::EqualityOnly, QpKind::Inequality,    QpKind::BoundsOnly,
                                         QpKind::Degenerate,   QpKind::RankDeficient, QpKind::Duplicated,
                                         QpKind::Mixed};

/// A random feasible problem of the given kind (feasible by construction: the sides are placed
/// around A x₀ for a random x₀ inside the bounds). `strictly_pd` false gives a rank-deficient H
/// (then every variable is bounded so the problem stays bounded).
DenseQp randomQp(std::mt19937& rng, int n, QpKind kind, bool strictly_pd);

/// Worst KKT violations of (x, y, z) in the convention (H+εI)x + g + Aᵀy + z = 0, each scaled:
/// stationarity by 1 + ‖Hx‖∞ + ‖g‖∞ + ‖Aᵀy‖∞ + ‖z‖∞, feasibility by max(1, |side|), complementarity
/// as |multiplier| · (distance to its side) / max(1, |side|).
struct KktError {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
  double worst() const;
};
KktError kktError(const DenseQp& qp, double regularization, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                  const Eigen::VectorXd& z);

/// ALGLIB minqp (dense IPM, tight tolerance). Returns false if ALGLIB reports failure.
bool alglibSolve(const DenseQp& qp, Eigen::VectorXd& x, double* objective = nullptr);

double qpObjective(const DenseQp& qp, const Eigen::VectorXd& x);

}  // namespace mot::testing

#pragma once
// Rank-revealing Householder QR with column pivoting, on blocks of preallocated storage.
//
//   M P = Q R,   Q = H₀H₁…H_{ρ−1} (Householder reflectors),   |R₀₀| ≥ |R₁₁| ≥ … 
//
// The factorisation stops at the numerical rank ρ: the first k whose largest remaining column norm
// is ≤ threshold (absolute: the solvers pass rank_tolerance × the norm of the level's unprojected
// matrix, so a task that lies numerically in the span of the levels above counts as rank 0). The columns ρ… of Q then span the orthogonal
// complement of range(M) — the null space of Mᵀ — which the hierarchical solvers use as the freedom
// left to lower priorities. Eigen's own decompositions resize their members whenever the size
// changes; the solvers' sizes change with the rank, so this one works in fixed-capacity buffers and
// never allocates after reserve().
#include <Eigen/Core>
#include <vector>

namespace mot::qp {

class PivotedQr {
 public:
  void reserve(int rows, int cols);
  /// Factors M (rows × cols ≤ capacity); returns the numerical rank ρ (pivots > threshold).
  int compute(const Eigen::Ref<const Eigen::MatrixXd>& M, double threshold);
  /// Factors Mᵀ completely: every step whose remaining column is not exactly zero, so that
  /// MᵀP = QR holds with all of R (the least-squares QP needs MMᵀ exactly, not truncated). rank() is
  /// then the number of reflectors; pivotsAbove(t) gives the numerical rank at threshold t.
  void computeTransposeFull(const Eigen::Ref<const Eigen::MatrixXd>& M);
  /// The number of leading pivots |R_kk| > threshold (pivots do not increase: column pivoting).
  int pivotsAbove(double threshold) const;
  int rank() const { return rank_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// R's first ρ rows (upper trapezoidal; entries below the diagonal are reflector data).
  Eigen::Ref<const Eigen::MatrixXd> packed() const { return qr_.topLeftCorner(rows_, cols_); }
  double r(int i, int j) const { return i <= j ? qr_(i, j) : 0.0; }
  /// Column k of M P is column permutation()[k] of M.
  const std::vector<int>& permutation() const { return perm_; }
  /// Z ← Z Q for Z with rows() columns.
  void applyQOnTheRight(Eigen::Ref<Eigen::MatrixXd> Z, Eigen::Ref<Eigen::VectorXd> workspace) const;
  /// X ← Q X for X with rows() rows.
  void applyQOnTheLeft(Eigen::Ref<Eigen::MatrixXd> X) const;
  /// v ← Q v and v ← Qᵀ v for v of size rows().
  void applyQ(Eigen::Ref<Eigen::VectorXd> v) const;
  void applyQt(Eigen::Ref<Eigen::VectorXd> v) const;

 private:
  int factor(double threshold);  // on qr_'s top-left rows_ × cols_
  Eigen::MatrixXd qr_;
  Eigen::VectorXd tau_, norms_;
  std::vector<int> perm_;
  int rows_ = 0, cols_ = 0, rank_ = 0;
};

}  // namespace mot::qp

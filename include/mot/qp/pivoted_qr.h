#pragma once
// Rank-revealing Householder QR with column pivoting, on blocks of preallocated storage.
//
//   Πᵀ M P = Q R,   Q = H₀H₁…H_{ρ−1} (Householder reflectors),   |R₀₀| ≥ |R₁₁| ≥ …
//
// compute() factors M with Π = I and stops at the numerical rank ρ: the first k whose largest
// remaining column norm is ≤ threshold (absolute: the solvers pass rank_tolerance × the norm of the
// level's unprojected matrix, so a task that lies numerically in the span of the levels above counts
// as rank 0). The columns ρ… of Q then span the orthogonal complement of range(M) — the null space of
// Mᵀ — which the hierarchical solvers use as the freedom left to lower priorities.
//
// computeTranspose() factors Mᵀ (completely with threshold 0, as the least-squares QP needs all of R),
// after moving the exactly-zero rows of Mᵀ to the end (Π): a task that touches few variables (a foot: the legs and the
// floating base, not the arms) then has reflectors only as long as the variables it touches, and Q is
// the identity on the rest. Every apply*() below includes Π, so callers see the orthogonal factor
// Q̂ = Π·diag(Q, I) of Mᵀ P = Q̂ R; its coordinates are R's rows first.
//
// Eigen's own decompositions resize their members whenever the size changes; the solvers' sizes
// change with the rank, so this one works in fixed-capacity buffers and never allocates after reserve().
#include <Eigen/Core>
#include <vector>

namespace mot::qp {

class PivotedQr {
 public:
  void reserve(int rows, int cols);
  /// Factors M (rows × cols ≤ capacity); returns the numerical rank ρ (pivots > threshold).
  int compute(const Eigen::Ref<const Eigen::MatrixXd>& M, double threshold);
  /// Factors Mᵀ (MᵀP = Q̂R), stopping as compute() does; with threshold 0, completely: every step whose
  /// remaining column is not exactly zero. rank() is the number of reflectors; pivotsAbove(t) gives
  /// the numerical rank at a larger threshold t.
  int computeTranspose(const Eigen::Ref<const Eigen::MatrixXd>& M, double threshold);
  /// The number of leading pivots |R_kk| > threshold (pivots do not increase: column pivoting).
  int pivotsAbove(double threshold) const;
  int rank() const { return rank_; }
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// R's first ρ rows (upper trapezoidal; entries below the diagonal are reflector data).
  Eigen::Ref<const Eigen::MatrixXd> packed() const { return qr_.topLeftCorner(active_, cols_); }
  double r(int i, int j) const { return i <= j ? qr_(i, j) : 0.0; }
  /// Column k of M P is column permutation()[k] of M.
  const std::vector<int>& permutation() const { return perm_; }
  /// Z ← Z Q for Z with rows() columns, in place: only after compute(), where Π = I.
  void applyQOnTheRight(Eigen::Ref<Eigen::MatrixXd> Z, Eigen::Ref<Eigen::VectorXd> workspace) const;
  /// out ← Z Q̂ (out of place, any Π).
  void applyQOnTheRight(const Eigen::Ref<const Eigen::MatrixXd>& Z, Eigen::Ref<Eigen::MatrixXd> out,
                        Eigen::Ref<Eigen::VectorXd> workspace) const;
  /// N ← columns from…rows()−1 of Q̂ (rows() × (rows() − from)): the null-space basis for rank `from`,
  /// formed from the reflectors alone (cheaper than applying them to an identity).
  void trailingColumns(int from, Eigen::Ref<Eigen::MatrixXd> N) const;
  /// Q ← Q̂ (rows() × rows()), formed by its reflectors applied to Π.
  void formQ(Eigen::Ref<Eigen::MatrixXd> Q, Eigen::Ref<Eigen::VectorXd> workspace) const;
  /// X ← Q̂ X for X with rows() rows.
  void applyQOnTheLeft(Eigen::Ref<Eigen::MatrixXd> X) const;
  /// v ← Q̂ v and v ← Q̂ᵀ v for v of size rows().
  void applyQ(Eigen::Ref<Eigen::VectorXd> v) const;
  void applyQt(Eigen::Ref<Eigen::VectorXd> v) const;
  /// The multiply-adds of applyQOnTheRight on a matrix with `rows` rows (to choose between it and
  /// trailingColumns followed by a product).
  double applyOnTheRightCost(int rows) const;
  double trailingColumnsCost(int from) const;

 private:
  int factor(double threshold);  // on qr_'s top-left active_ × cols_
  Eigen::MatrixXd qr_;
  Eigen::VectorXd tau_, norms_;
  mutable Eigen::VectorXd work_;
  mutable Eigen::MatrixXd scratch_;
  std::vector<int> perm_, row_order_;  // row_order_[i]: the row of Mᵀ stored as row i (Π), if permuted_
  int rows_ = 0, cols_ = 0, rank_ = 0, active_ = 0;
  bool permuted_ = false;
};

}  // namespace mot::qp

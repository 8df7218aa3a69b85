#pragma once
// Private to src/solvers: a factor F with FᵀF = W for a task weight, so ‖A x − b‖²_W = ‖F(A x − b)‖².
// From the pivoted LDLᵀ (W = PᵀLDLᵀP, which handles semi-definite W): F = D^{1/2} Lᵀ P. The identity
// (the default weight) is detected and skipped; a diagonal W (a scaled task, a per-row weight) gets
// F = diag(√w_ii) without a factorisation, and callers scale rows instead of multiplying by F. Eigen's
// LDLT is sized once, so compute() does not allocate (the eigensolver would: its Householder sequence
// needs a workspace).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace mot::solvers::detail {

class WeightRoot {
 public:
  void reserve(int rows) {
    // Sized by a first factorisation (not by assigning LDLT(size): that copies an uninitialised
    // status member, which UBSan rightly reports).
    ldlt_.compute(Eigen::MatrixXd::Identity(std::max(rows, 1), std::max(rows, 1)));
    F_.setZero(rows, rows);
    G_.setZero(rows, rows);
    d_.setZero(rows);
    I_.setIdentity(std::max(rows, 1), std::max(rows, 1));
  }
  /// Returns false if W is not symmetric positive semi-definite (up to rounding).
  bool compute(const Eigen::Ref<const Eigen::MatrixXd>& W) {
    const Eigen::Index r = W.rows();
    // Bitwise against a stored identity, a column at a time (memcmp is vectorised; a −0.0 off the
    // diagonal only sends W down the general path, which handles it too).
    identity_ = r <= I_.rows();
    for (Eigen::Index j = 0; j < r && identity_; ++j)
      identity_ = std::memcmp(W.col(j).data(), I_.col(j).data(), sizeof(double) * r) == 0;
    norm_ = 1.0;
    diagonal_ = false;
    if (identity_ || r == 0) return true;
    diagonal_ = true;
    for (Eigen::Index j = 0; j < r && diagonal_; ++j)
      for (Eigen::Index i = 0; i < r && diagonal_; ++i) diagonal_ = i == j || W(i, j) == 0.0;
    if (diagonal_) {
      const double trace = W.trace();
      for (Eigen::Index k = 0; k < r; ++k) {
        if (W(k, k) < -1e-12 * std::max(trace, 1e-300)) return false;
        d_[k] = std::sqrt(std::max(W(k, k), 0.0));
      }
      F_.topLeftCorner(r, r).setZero();
      F_.diagonal().head(r) = d_.head(r);
      norm_ = std::sqrt(std::max(trace, 0.0));
      return true;
    }
    ldlt_.compute(W);
    if (ldlt_.info() != Eigen::Success) return false;
    const double trace = W.trace();
    norm_ = std::sqrt(std::max(trace, 0.0));  // ‖F‖_F ≥ ‖F‖₂: only used to scale thresholds
    const auto& D = ldlt_.vectorD();
    // F = D^{1/2}(PᵀL)ᵀ. PᵀL is formed the way LDLT::solve applies Pᵀ (in place, on the left);
    // Eigen's matrix * transpositions on the right composes the swaps in the other order.
    const auto& packed = ldlt_.matrixLDLT();
    for (Eigen::Index j = 0; j < r; ++j)
      for (Eigen::Index i = 0; i < r; ++i) G_(i, j) = i > j ? packed(i, j) : (i == j ? 1.0 : 0.0);
    G_ = ldlt_.transpositionsP().transpose() * G_;
    for (Eigen::Index k = 0; k < r; ++k) {
      if (D[k] < -1e-12 * std::max(trace, 1e-300)) return false;
      F_.row(k) = std::sqrt(std::max(D[k], 0.0)) * G_.col(k).transpose();
    }
    return true;
  }
  bool identity() const { return identity_; }
  /// W diagonal (and not the identity): F = diag(d()).
  bool diagonal() const { return diagonal_; }
  const Eigen::VectorXd& d() const { return d_; }
  double norm() const { return norm_; }  ///< an upper bound of ‖F‖₂
  const Eigen::MatrixXd& F() const { return F_; }

 private:
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  Eigen::MatrixXd F_, G_, I_;
  Eigen::VectorXd d_;
  bool identity_ = true, diagonal_ = false;
  double norm_ = 1.0;
};

}  // namespace mot::solvers::detail

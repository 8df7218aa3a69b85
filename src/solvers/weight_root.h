#pragma once
// Private to src/solvers: a factor F with FᵀF = W for a task weight, so ‖A x − b‖²_W = ‖F(A x − b)‖².
// F = diag(√max(λ,0)) Vᵀ from W = V diag(λ) Vᵀ; the identity (the default weight) is detected and
// skipped. The eigensolver is sized once, so compute() does not allocate.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace mot::solvers::detail {

class WeightRoot {
 public:
  void reserve(int rows) {
    solver_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(std::max(rows, 1));
    F_.setZero(rows, rows);
    W_.setZero(rows, rows);
  }
  /// Returns false if W is not symmetric positive semi-definite (up to rounding).
  bool compute(const Eigen::Ref<const Eigen::MatrixXd>& W) {
    const Eigen::Index r = W.rows();
    identity_ = true;
    for (Eigen::Index j = 0; j < r && identity_; ++j)
      for (Eigen::Index i = 0; i < r; ++i)
        if (W(i, j) != (i == j ? 1.0 : 0.0)) {
          identity_ = false;
          break;
        }
    norm_ = 1.0;
    if (identity_ || r == 0) return true;
    W_ = W;
    solver_.compute(W_);
    if (solver_.info() != Eigen::Success) return false;
    const auto& values = solver_.eigenvalues();
    const double largest = std::max(values.cwiseAbs().maxCoeff(), 1e-300);
    norm_ = std::sqrt(std::max(values.maxCoeff(), 0.0));
    for (Eigen::Index k = 0; k < r; ++k) {
      if (values[k] < -1e-10 * largest) return false;
      F_.row(k) = std::sqrt(std::max(values[k], 0.0)) * solver_.eigenvectors().col(k).transpose();
    }
    return true;
  }
  bool identity() const { return identity_; }
  double norm() const { return norm_; }  ///< ‖F‖₂
  const Eigen::MatrixXd& F() const { return F_; }

 private:
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver_;
  Eigen::MatrixXd F_, W_;
  bool identity_ = true;
  double norm_ = 1.0;
};

}  // namespace mot::solvers::detail

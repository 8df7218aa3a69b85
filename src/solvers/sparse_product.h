#pragma once
// Private to src/solvers: out = A · Z for a task matrix A that is often mostly zero in the whole-body
// variables (a foot does not move the arms, a posture row touches one joint). When at least half of A
// is exactly zero, only its nonzeros are used (compressed by columns, each cycle: the pattern may
// change); otherwise the dense product. Sized once by reserve(); multiply() does not allocate.
#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace mot::solvers::detail {

class SparseProduct {
 public:
  void reserve(int rows, int cols) {
    start_.assign(cols + 1, 0);
    row_.assign(std::max(rows * cols, 1), 0);
    value_.setZero(std::max(rows * cols, 1));
  }
  /// out (A.rows() × Z.cols()) = A · Z, A.cols() = Z.rows() within the reserved sizes.
  void multiply(const Eigen::MatrixXd& A, const Eigen::Ref<const Eigen::MatrixXd>& Z, Eigen::Ref<Eigen::MatrixXd> out) {
    const int r = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
    int count = 0;
    for (int l = 0; l < n; ++l) {
      start_[l] = count;
      const double* a = A.col(l).data();
      for (int t = 0; t < r; ++t)
        if (a[t] != 0.0) {
          row_[count] = t;
          value_[count++] = a[t];
        }
    }
    start_[n] = count;
    if (2 * count > r * n) {
      out.noalias() = A * Z;
      return;
    }
    // Row i of out gathers a · (row l of Z) for each nonzero a = A(i, l).
    out.setZero();
    for (int l = 0; l < n; ++l)
      for (int p = start_[l]; p < start_[l + 1]; ++p) out.row(row_[p]) += value_[p] * Z.row(l);
  }

 private:
  std::vector<int> start_, row_;
  Eigen::VectorXd value_;
};

}  // namespace mot::solvers::detail

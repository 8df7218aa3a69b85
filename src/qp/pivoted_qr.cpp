#include "mot/qp/pivoted_qr.h"

#include <algorithm>
#include <cmath>

namespace mot::qp {

void PivotedQr::reserve(int rows, int cols) {
  rows = std::max(rows, 1);
  cols = std::max(cols, 1);
  qr_.setZero(rows, cols);
  tau_.setZero(std::min(rows, cols));
  norms_.setZero(cols);
  perm_.assign(cols, 0);
}

int PivotedQr::compute(const Eigen::Ref<const Eigen::MatrixXd>& M, double threshold) {
  rows_ = static_cast<int>(M.rows());
  cols_ = static_cast<int>(M.cols());
  if (rows_ > qr_.rows() || cols_ > qr_.cols()) reserve(std::max<int>(rows_, qr_.rows()), std::max<int>(cols_, qr_.cols()));
  qr_.topLeftCorner(rows_, cols_) = M;
  return factor(threshold);
}

void PivotedQr::computeTransposeFull(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  rows_ = static_cast<int>(M.cols());
  cols_ = static_cast<int>(M.rows());
  if (rows_ > qr_.rows() || cols_ > qr_.cols()) reserve(std::max<int>(rows_, qr_.rows()), std::max<int>(cols_, qr_.cols()));
  qr_.topLeftCorner(rows_, cols_) = M.transpose();
  factor(0.0);
}

int PivotedQr::pivotsAbove(double threshold) const {
  int k = 0;
  while (k < rank_ && std::abs(qr_(k, k)) > threshold) ++k;
  return k;
}

int PivotedQr::factor(double threshold) {
  auto A = qr_.topLeftCorner(rows_, cols_);
  for (int j = 0; j < cols_; ++j) perm_[j] = j;
  const int steps = std::min(rows_, cols_);
  rank_ = 0;
  for (int k = 0; k < steps; ++k) {
    // Exact remaining norms (not downdated): sizes are small and this keeps the rank decision clean.
    int best = k;
    double best_norm = -1.0;
    for (int j = k; j < cols_; ++j) {
      const double norm = A.col(j).tail(rows_ - k).norm();
      if (norm > best_norm) {
        best_norm = norm;
        best = j;
      }
    }
    if (best_norm <= threshold || best_norm == 0.0) break;
    if (best != k) {
      A.col(k).swap(A.col(best));
      std::swap(perm_[k], perm_[best]);
    }
    // Householder reflector H = I − τ v vᵀ with v₀ = 1 mapping the column to β e₀.
    auto x = A.col(k).tail(rows_ - k);
    const double alpha = x[0];
    const double beta = alpha >= 0 ? -best_norm : best_norm;
    const double v0 = alpha - beta;
    tau_[k] = (beta - alpha) / beta;
    x.tail(rows_ - k - 1) /= v0;
    x[0] = beta;
    for (int j = k + 1; j < cols_; ++j) {
      auto c = A.col(j).tail(rows_ - k);
      const double dot = c[0] + x.tail(rows_ - k - 1).dot(c.tail(rows_ - k - 1));
      const double f = tau_[k] * dot;
      c[0] -= f;
      c.tail(rows_ - k - 1) -= f * x.tail(rows_ - k - 1);
    }
    rank_ = k + 1;
  }
  return rank_;
}

void PivotedQr::applyQOnTheRight(Eigen::Ref<Eigen::MatrixXd> Z, Eigen::Ref<Eigen::VectorXd> w) const {
  // Z Q = Z H₀ H₁ … : apply H₀ first. Z H = Z − τ (Z v) vᵀ.
  for (int k = 0; k < rank_; ++k) {
    const int len = rows_ - k;
    const auto v = qr_.col(k).segment(k + 1, len - 1);
    auto block = Z.middleCols(k, len);
    auto zv = w.head(Z.rows());
    zv = block.col(0);
    zv.noalias() += block.rightCols(len - 1) * v;
    zv *= tau_[k];
    block.col(0) -= zv;
    block.rightCols(len - 1).noalias() -= zv * v.transpose();
  }
}

void PivotedQr::applyQOnTheLeft(Eigen::Ref<Eigen::MatrixXd> X) const {
  // Q X = H₀(H₁(…H_{ρ−1}X)): the last reflector first. H X = X − τ v (vᵀX), column by column.
  for (int k = rank_ - 1; k >= 0; --k) {
    const int len = rows_ - k;
    const auto v = qr_.col(k).segment(k + 1, len - 1);
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      auto s = X.col(c).segment(k, len);
      const double f = tau_[k] * (s[0] + v.dot(s.tail(len - 1)));
      s[0] -= f;
      s.tail(len - 1) -= f * v;
    }
  }
}

void PivotedQr::applyQ(Eigen::Ref<Eigen::VectorXd> y) const {
  for (int k = rank_ - 1; k >= 0; --k) {
    const int len = rows_ - k;
    const auto v = qr_.col(k).segment(k + 1, len - 1);
    auto s = y.segment(k, len);
    const double f = tau_[k] * (s[0] + v.dot(s.tail(len - 1)));
    s[0] -= f;
    s.tail(len - 1) -= f * v;
  }
}

void PivotedQr::applyQt(Eigen::Ref<Eigen::VectorXd> y) const {
  for (int k = 0; k < rank_; ++k) {
    const int len = rows_ - k;
    const auto v = qr_.col(k).segment(k + 1, len - 1);
    auto s = y.segment(k, len);
    const double f = tau_[k] * (s[0] + v.dot(s.tail(len - 1)));
    s[0] -= f;
    s.tail(len - 1) -= f * v;
  }
}

}  // namespace mot::qp

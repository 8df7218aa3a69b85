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
  work_.setZero(rows);
  scratch_.setZero(rows, rows);
  perm_.assign(cols, 0);
  row_order_.assign(rows, 0);
}

int PivotedQr::compute(const Eigen::Ref<const Eigen::MatrixXd>& M, double threshold) {
  rows_ = active_ = static_cast<int>(M.rows());
  cols_ = static_cast<int>(M.cols());
  permuted_ = false;
  if (rows_ > qr_.rows() || cols_ > qr_.cols()) reserve(std::max<int>(rows_, qr_.rows()), std::max<int>(cols_, qr_.cols()));
  qr_.topLeftCorner(rows_, cols_) = M;
  return factor(threshold);
}

int PivotedQr::computeTranspose(const Eigen::Ref<const Eigen::MatrixXd>& M, double threshold) {
  rows_ = static_cast<int>(M.cols());
  cols_ = static_cast<int>(M.rows());
  if (rows_ > qr_.rows() || cols_ > qr_.cols()) reserve(std::max<int>(rows_, qr_.rows()), std::max<int>(cols_, qr_.cols()));
  // Rows of Mᵀ (columns of M) that are exactly zero go last and are not stored: they stay zero under
  // every reflector, so Q̂ is the identity on them.
  active_ = 0;
  int zero = rows_;
  for (int i = 0; i < rows_; ++i) {
    if (cols_ > 0 && (M.col(i).array() != 0.0).any())
      row_order_[active_++] = i;
    else
      row_order_[--zero] = i;
  }
  permuted_ = active_ < rows_;
  if (permuted_) {
    std::reverse(row_order_.begin() + active_, row_order_.begin() + rows_);
    for (int i = 0; i < active_; ++i) qr_.row(i).head(cols_) = M.col(row_order_[i]).transpose();
  } else {
    qr_.topLeftCorner(rows_, cols_) = M.transpose();
  }
  return factor(threshold);
}

int PivotedQr::pivotsAbove(double threshold) const {
  int k = 0;
  while (k < rank_ && std::abs(qr_(k, k)) > threshold) ++k;
  return k;
}

int PivotedQr::factor(double threshold) {
  const int rows = active_;
  auto A = qr_.topLeftCorner(rows, cols_);
  for (int j = 0; j < cols_; ++j) perm_[j] = j;
  const int steps = std::min(rows, cols_);
  rank_ = 0;
  for (int k = 0; k < steps; ++k) {
    // Exact remaining norms (not downdated): sizes are small and this keeps the rank decision clean.
    int best = k;
    double best_norm = -1.0;
    for (int j = k; j < cols_; ++j) {
      const double norm = A.col(j).tail(rows - k).norm();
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
    auto x = A.col(k).tail(rows - k);
    const double alpha = x[0];
    const double beta = alpha >= 0 ? -best_norm : best_norm;
    const double v0 = alpha - beta;
    tau_[k] = (beta - alpha) / beta;
    x.tail(rows - k - 1) /= v0;
    x[0] = beta;
    for (int j = k + 1; j < cols_; ++j) {
      auto c = A.col(j).tail(rows - k);
      const double dot = c[0] + x.tail(rows - k - 1).dot(c.tail(rows - k - 1));
      const double f = tau_[k] * dot;
      c[0] -= f;
      c.tail(rows - k - 1) -= f * x.tail(rows - k - 1);
    }
    rank_ = k + 1;
  }
  return rank_;
}

void PivotedQr::applyQOnTheRight(Eigen::Ref<Eigen::MatrixXd> Z, Eigen::Ref<Eigen::VectorXd> w) const {
  // Z Q = Z H₀ H₁ … : apply H₀ first. Z H = Z − τ (Z v) vᵀ. (Π = I here: compute(), or no zero rows.)
  for (int k = 0; k < rank_; ++k) {
    const int len = active_ - k;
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

void PivotedQr::applyQOnTheRight(const Eigen::Ref<const Eigen::MatrixXd>& Z, Eigen::Ref<Eigen::MatrixXd> out,
                                 Eigen::Ref<Eigen::VectorXd> w) const {
  // Z Q̂ = (Z Π) diag(Q, I): gather the columns, then the reflectors on the first active_ ones.
  for (int i = 0; i < rows_; ++i) out.col(i) = Z.col(permuted_ ? row_order_[i] : i);
  applyQOnTheRight(out.leftCols(active_), w);
}

void PivotedQr::formQ(Eigen::Ref<Eigen::MatrixXd> Q, Eigen::Ref<Eigen::VectorXd> w) const {
  auto out = Q.topLeftCorner(rows_, rows_);
  out.setZero();
  for (int i = 0; i < rows_; ++i) out(permuted_ ? row_order_[i] : i, i) = 1.0;
  applyQOnTheRight(out.leftCols(active_), w);  // Π diag(Q, I): the reflectors act on Π's first columns
}

void PivotedQr::trailingColumns(int from, Eigen::Ref<Eigen::MatrixXd> N) const {
  // Columns from… of diag(Q, I) in Q's own coordinates, then Π puts the rows in place. The first
  // `dense` of them have a Q part: Q = H₀…H_{ρ−1} applied to the identity's columns, last reflector
  // first (each touches rows k… only); the others are unit vectors (variables M does not touch).
  const int cols = rows_ - from;
  const int dense = std::max(active_ - from, 0);
  auto out = N.topLeftCorner(rows_, cols);
  out.setZero();
  if (dense > 0) {
    Eigen::Ref<Eigen::MatrixXd> X = permuted_ ? Eigen::Ref<Eigen::MatrixXd>(scratch_.topLeftCorner(active_, dense))
                                              : Eigen::Ref<Eigen::MatrixXd>(out.topLeftCorner(active_, dense));
    if (permuted_) X.setZero();
    for (int c = 0; c < dense; ++c) X(from + c, c) = 1.0;
    for (int k = rank_ - 1; k >= 0; --k) {
      const int len = active_ - k;
      const auto v = qr_.col(k).segment(k + 1, len - 1);
      for (int c = 0; c < dense; ++c) {
        auto s = X.col(c).segment(k, len);
        const double f = tau_[k] * (s[0] + v.dot(s.tail(len - 1)));
        s[0] -= f;
        s.tail(len - 1) -= f * v;
      }
    }
    if (permuted_)
      for (int c = 0; c < dense; ++c)
        for (int i = 0; i < active_; ++i) out(row_order_[i], c) = X(i, c);
  }
  for (int c = dense; c < cols; ++c) out(row_order_[from + c], c) = 1.0;
}

double PivotedQr::applyOnTheRightCost(int rows) const {
  double sum = 0;
  for (int k = 0; k < rank_; ++k) sum += active_ - k;
  return 2.0 * rows * sum;
}

double PivotedQr::trailingColumnsCost(int from) const {
  double sum = 0;
  for (int k = 0; k < rank_; ++k) sum += active_ - k;
  return 2.0 * std::max(active_ - from, 0) * sum;
}

void PivotedQr::applyQOnTheLeft(Eigen::Ref<Eigen::MatrixXd> X) const {
  // Q̂ X = Π diag(Q, I) X: Q = H₀(H₁(…H_{ρ−1}·)) on the first active_ rows, the last reflector first,
  // then the rows scattered by Π. H X = X − τ v (vᵀX), column by column.
  for (Eigen::Index c = 0; c < X.cols(); ++c) applyQ(X.col(c));
}

void PivotedQr::applyQ(Eigen::Ref<Eigen::VectorXd> y) const {
  for (int k = rank_ - 1; k >= 0; --k) {
    const int len = active_ - k;
    const auto v = qr_.col(k).segment(k + 1, len - 1);
    auto s = y.segment(k, len);
    const double f = tau_[k] * (s[0] + v.dot(s.tail(len - 1)));
    s[0] -= f;
    s.tail(len - 1) -= f * v;
  }
  if (permuted_) {
    work_.head(rows_) = y;
    for (int i = 0; i < rows_; ++i) y[row_order_[i]] = work_[i];
  }
}

void PivotedQr::applyQt(Eigen::Ref<Eigen::VectorXd> y) const {
  if (permuted_) {
    work_.head(rows_) = y;
    for (int i = 0; i < rows_; ++i) y[i] = work_[row_order_[i]];
  }
  for (int k = 0; k < rank_; ++k) {
    const int len = active_ - k;
    const auto v = qr_.col(k).segment(k + 1, len - 1);
    auto s = y.segment(k, len);
    const double f = tau_[k] * (s[0] + v.dot(s.tail(len - 1)));
    s[0] -= f;
    s.tail(len - 1) -= f * v;
  }
}

}  // namespace mot::qp

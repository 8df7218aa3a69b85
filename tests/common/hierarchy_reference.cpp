#include "common/hierarchy_reference.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/qp_reference.h"

namespace mot::testing {

namespace {
using LongMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using LongVector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

// Lawson & Hanson's NNLS: min ‖C μ − f‖ over μ ≥ 0, in long double; the passive set's least squares by a
// complete orthogonal decomposition (the active normals are often dependent).
LongVector nnls(const LongMatrix& C, const LongVector& f) {
  const Eigen::Index k = C.cols();
  LongVector mu = LongVector::Zero(k);
  std::vector<bool> passive(static_cast<std::size_t>(k), false);
  const long double tol = 1e-15L * std::max<long double>(1.0L, C.cwiseAbs().maxCoeff()) * std::max<long double>(1.0L, f.cwiseAbs().maxCoeff());
  for (int outer = 0; outer < 3 * static_cast<int>(k) + 10; ++outer) {
    const LongVector w = C.transpose() * (f - C * mu);
    Eigen::Index best = -1;
    long double most = tol;
    for (Eigen::Index j = 0; j < k; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w[j] > most) {
        most = w[j];
        best = j;
      }
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < 3 * static_cast<int>(k) + 10; ++inner) {
      std::vector<Eigen::Index> idx;
      for (Eigen::Index j = 0; j < k; ++j)
        if (passive[static_cast<std::size_t>(j)]) idx.push_back(j);
      LongMatrix Cp(C.rows(), static_cast<Eigen::Index>(idx.size()));
      for (std::size_t t = 0; t < idx.size(); ++t) Cp.col(static_cast<Eigen::Index>(t)) = C.col(idx[t]);
      const LongVector zp = Eigen::CompleteOrthogonalDecomposition<LongMatrix>(Cp).solve(f);
      bool all_positive = true;
      for (Eigen::Index t = 0; t < zp.size(); ++t) all_positive = all_positive && zp[t] > 0;
      if (all_positive) {
        mu.setZero();
        for (std::size_t t = 0; t < idx.size(); ++t) mu[idx[t]] = zp[static_cast<Eigen::Index>(t)];
        break;
      }
      long double alpha = 1.0L;
      for (std::size_t t = 0; t < idx.size(); ++t) {
        const long double z = zp[static_cast<Eigen::Index>(t)], m = mu[idx[t]];
        if (z <= 0) alpha = std::min(alpha, m / (m - z));
      }
      for (std::size_t t = 0; t < idx.size(); ++t) {
        mu[idx[t]] += alpha * (zp[static_cast<Eigen::Index>(t)] - mu[idx[t]]);
        if (mu[idx[t]] <= 0) {
          mu[idx[t]] = 0;
          passive[static_cast<std::size_t>(idx[t])] = false;
        }
      }
    }
  }
  return mu;
}

// The first-order referee of Certificate, for min ½yᵀHy + gᵀy over lA ≤ A y ≤ uA at y = 0 (lA ≤ 0 ≤ uA).
void firstOrderReferee(const DenseQp& qp, double side_tolerance, double* residual, double* improvement) {
  const Eigen::Index k = qp.g.size(), rows = qp.A.rows();
  std::vector<Eigen::Index> row;
  std::vector<long double> sign;  // +1: upper side active (aᵀd ≤ 0 keeps it), −1: lower side
  for (Eigen::Index r = 0; r < rows; ++r) {
    if (qp.uA[r] <= side_tolerance * std::max(1.0, std::abs(qp.uA[r]))) {
      row.push_back(r);
      sign.push_back(1.0L);
    }
    if (qp.lA[r] >= -side_tolerance * std::max(1.0, std::abs(qp.lA[r]))) {
      row.push_back(r);
      sign.push_back(-1.0L);
    }
  }
  const LongVector g = qp.g.cast<long double>();
  LongMatrix C(k, static_cast<Eigen::Index>(row.size()));
  for (std::size_t t = 0; t < row.size(); ++t)
    C.col(static_cast<Eigen::Index>(t)) = sign[t] * qp.A.row(row[t]).transpose().cast<long double>();
  // g + C μ = 0 with μ ≥ 0 is the KKT condition: fit C μ to −g.
  const LongVector mu = row.empty() ? LongVector() : nnls(C, -g);
  const LongVector rho = row.empty() ? g : LongVector(g + C * mu);
  *residual = static_cast<double>(rho.norm() / std::max<long double>(1.0L, g.norm()));
  // Along d = −ρ: gᵀd = −‖ρ‖² (up to the fit's rounding), every active side kept to first order.
  const LongVector d = -rho;
  const long double slope = g.dot(d), curvature = d.dot(qp.H.cast<long double>() * d);
  if (!(slope < 0)) {
    *improvement = 0.0;
    return;
  }
  long double t_max = std::numeric_limits<long double>::infinity();
  const LongVector Ad = qp.A.cast<long double>() * d;
  for (Eigen::Index r = 0; r < rows; ++r) {
    if (Ad[r] > 0) t_max = std::min<long double>(t_max, std::max<long double>(0.0L, qp.uA[r]) / Ad[r]);
    if (Ad[r] < 0) t_max = std::min<long double>(t_max, std::min<long double>(0.0L, qp.lA[r]) / Ad[r]);
  }
  const long double t = curvature > 0 ? std::min(t_max, -slope / curvature) : t_max;
  *improvement = std::isfinite(static_cast<double>(t)) ? static_cast<double>(-(t * slope + 0.5L * t * t * curvature)) : 0.0;
}
}  // namespace

double taskValue(const mot::solvers::Level& L, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = L.A * x - L.b;
  return 0.5 * r.dot(L.W * r) + (L.c.size() ? L.c.dot(x) : 0.0);
}

// Reference: level i as its own QP in ALGLIB, higher levels as equalities U x = U x_{i−1}^ref with U
// an orthonormal basis (from an SVD, independently of the solver) of the stacked W^{1/2}A rows above.
// Returns the level ALGLIB failed at (−1: all solved).
int referenceHierarchy(const mot::solvers::Problem& p, double lambda, std::vector<Eigen::VectorXd>& optima,
                       std::vector<double>* violations, bool exact_equalities) {
  const int n = p.n;
  Eigen::MatrixXd stacked(0, n);
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(n);
  optima.clear();
  for (size_t i = 0; i < p.levels.size(); ++i) {
    const auto& L = p.levels[i];
    mot::testing::DenseQp qp;
    qp.H = L.A.transpose() * L.W * L.A + lambda * Eigen::MatrixXd::Identity(n, n);
    qp.g = -L.A.transpose() * L.W * L.b;
    if (L.c.size()) qp.g += L.c;
    // Rows: global, local of levels ≤ i, then the equalities of the levels above.
    int rows = p.global.rows();
    for (size_t j = 0; j <= i; ++j) rows += p.levels[j].constraints.rows();
    Eigen::MatrixXd U;
    if (stacked.rows() > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked, Eigen::ComputeFullV);
      const auto& s = svd.singularValues();
      int rank = 0;
      while (rank < s.size() && s[rank] > 1e-9 * s[0]) ++rank;
      U = svd.matrixV().leftCols(rank).transpose();
    }
    qp.A.resize(rows + U.rows(), n);
    qp.lA.resize(rows + U.rows());
    qp.uA.resize(rows + U.rows());
    int row = 0;
    auto add = [&](const mot::solvers::LinearConstraints& c) {
      qp.A.middleRows(row, c.rows()) = c.C;
      qp.lA.segment(row, c.rows()) = c.lower;
      qp.uA.segment(row, c.rows()) = c.upper;
      row += c.rows();
    };
    add(p.global);
    for (size_t j = 0; j <= i; ++j) add(p.levels[j].constraints);
    if (U.rows() > 0) {
      qp.A.bottomRows(U.rows()) = U;
      qp.lA.tail(U.rows()) = qp.uA.tail(U.rows()) = U * previous;
    }
    qp.l = p.lower_bound;
    qp.u = p.upper_bound;
    Eigen::VectorXd x;
    if (exact_equalities) {
      // Only equality rows and no bounds: the KKT system, solved directly.
      const int me = static_cast<int>(qp.A.rows());
      Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + me, n + me);
      K.topLeftCorner(n, n) = qp.H;
      K.topRightCorner(n, me) = qp.A.transpose();
      K.bottomLeftCorner(me, n) = qp.A;
      Eigen::VectorXd rhs(n + me);
      rhs << -qp.g, qp.lA;
      x = K.fullPivLu().solve(rhs).head(n);
    } else if (!mot::testing::alglibSolve(qp, x)) {
      return static_cast<int>(i);
    }
    optima.push_back(x);
    previous = x;
    if (violations) {
      double v = 0;
      const Eigen::VectorXd Ax = qp.A * x;
      for (int t = 0; t < qp.A.rows(); ++t) v = std::max({v, qp.lA[t] - Ax[t], Ax[t] - qp.uA[t]});
      for (int t = 0; t < qp.l.size(); ++t) v = std::max({v, qp.l[t] - x[t], x[t] - qp.u[t]});
      violations->push_back(v);
    }
    // W^{1/2} A: the symmetric root.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(L.W);
    const Eigen::MatrixXd F = es.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
    Eigen::MatrixXd next(stacked.rows() + L.rows(), n);
    next << stacked, F * L.A;
    stacked = next;
  }
  return -1;
}

Certificate certify(const mot::solvers::Problem& p, const Eigen::VectorXd& x) {
  const double lambda = 1e-12;  // conditioning only: the levels' values are judged without a regularisation
  const int n = p.n;
  Certificate out;
  auto relViolation = [](double value, double lo, double hi) {
    return std::max((lo - value) / std::max(1.0, std::abs(lo)), (value - hi) / std::max(1.0, std::abs(hi)));
  };
  for (int i = 0; i < n; ++i)
    if (p.lower_bound.size()) out.violation = std::max(out.violation, relViolation(x[i], p.lower_bound[i], p.upper_bound[i]));
  auto rowsViolation = [&](const mot::solvers::LinearConstraints& c) {
    const Eigen::VectorXd Cx = c.C * x;
    for (int r = 0; r < c.rows(); ++r) out.violation = std::max(out.violation, relViolation(Cx[r], c.lower[r], c.upper[r]));
  };
  rowsViolation(p.global);
  for (const auto& L : p.levels) rowsViolation(L.constraints);

  Eigen::MatrixXd stacked(0, n);
  for (std::size_t i = 0; i < p.levels.size(); ++i) {
    const auto& L = p.levels[i];
    Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(n, n);
    if (stacked.rows() > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked, Eigen::ComputeFullV);
      const auto& s = svd.singularValues();
      int rank = 0;
      while (rank < s.size() && s[rank] > 1e-9 * s[0]) ++rank;
      Z = svd.matrixV().rightCols(n - rank);
    }
    const Eigen::VectorXd r = L.A * x - L.b;
    const double value = 0.5 * r.dot(L.W * r) + (L.c.size() ? L.c.dot(x) : 0.0);
    out.value.push_back(value);
    const int k = static_cast<int>(Z.cols());
    if (k == 0) {
      out.kkt_residual.push_back(0.0);
      out.exact_improvement.push_back(0.0);
      out.improvement.push_back(0.0);
      out.step_violation.push_back(0.0);
      out.step.push_back(0.0);
    } else {
      DenseQp qp;
      const Eigen::MatrixXd AZ = L.A * Z;
      qp.H = AZ.transpose() * L.W * AZ + lambda * Eigen::MatrixXd::Identity(k, k);
      Eigen::VectorXd grad = L.A.transpose() * (L.W * r) + lambda * x;
      if (L.c.size()) grad += L.c;
      qp.g = Z.transpose() * grad;
      // Rows: the bounds (x + Z y within them), the global rows, the local rows of the levels ≤ i.
      int rows = p.lower_bound.size() ? n : 0;
      rows += p.global.rows();
      for (std::size_t j = 0; j <= i; ++j) rows += p.levels[j].constraints.rows();
      qp.A.resize(rows, k);
      qp.lA.resize(rows);
      qp.uA.resize(rows);
      int row = 0;
      if (p.lower_bound.size()) {
        qp.A.topRows(n) = Z;
        qp.lA.head(n) = p.lower_bound - x;
        qp.uA.head(n) = p.upper_bound - x;
        row = n;
      }
      auto add = [&](const mot::solvers::LinearConstraints& c) {
        qp.A.middleRows(row, c.rows()) = c.C * Z;
        const Eigen::VectorXd Cx = c.C * x;
        // x meets the rows only to the solver's tolerance: widen each side to contain y = 0.
        qp.lA.segment(row, c.rows()) = (c.lower - Cx).cwiseMin(0.0);
        qp.uA.segment(row, c.rows()) = (c.upper - Cx).cwiseMax(0.0);
        row += c.rows();
      };
      add(p.global);
      for (std::size_t j = 0; j <= i; ++j) add(p.levels[j].constraints);
      if (p.lower_bound.size()) {
        qp.lA.head(n) = qp.lA.head(n).cwiseMin(0.0);
        qp.uA.head(n) = qp.uA.head(n).cwiseMax(0.0);
      }
      double residual = 0, exact = 0;
      firstOrderReferee(qp, 1e-9, &residual, &exact);
      out.kkt_residual.push_back(residual);
      out.exact_improvement.push_back(exact);
      Eigen::VectorXd y;
      double objective = 0;
      if (!alglibSolve(qp, y, &objective)) {
        out.solved = false;
        out.improvement.push_back(0.0);
        out.step_violation.push_back(0.0);
        out.step.push_back(0.0);
      } else {
        out.improvement.push_back(std::max(0.0, -objective));  // the QP's value at y = 0 is 0
        // How far the improving step leaves the constraints (ALGLIB's IPM stops slightly outside).
        const Eigen::VectorXd Ay = qp.A * y;
        double v = 0;
        for (int t = 0; t < qp.A.rows(); ++t)
          v = std::max({v, (qp.lA[t] - Ay[t]) / std::max(1.0, std::abs(qp.lA[t])), (Ay[t] - qp.uA[t]) / std::max(1.0, std::abs(qp.uA[t]))});
        out.step_violation.push_back(v);
        out.step.push_back(y.norm());
      }
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(L.W);
    const Eigen::MatrixXd F = es.eigenvalues().cwiseMax(0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
    Eigen::MatrixXd next(stacked.rows() + L.rows(), n);
    next << stacked, F * L.A;
    stacked = next;
  }
  return out;
}

}  // namespace mot::testing

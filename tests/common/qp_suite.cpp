#include "common/qp_suite.h"

#include "common/qp_reference.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include "mot/common/math.h"

namespace mot::testing {
namespace {
using mot::kInf;

Eigen::VectorXd uniform(std::mt19937& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> U(lo, hi);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = U(rng);
  return v;
}

Eigen::MatrixXd orthonormal(std::mt19937& rng, int n) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(gaussian(rng, n, n));
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

// Rows and a box around a feasible point x_f, at distances scaled by `width`.
void sidesAround(std::mt19937& rng, DenseQp& qp, const Eigen::VectorXd& xf, double width, bool box) {
  const int n = static_cast<int>(xf.size()), m = qp.m();
  const Eigen::VectorXd ax = qp.A * xf;
  qp.lA = ax - width * uniform(rng, m, 0.0, 1.0);
  qp.uA = ax + width * uniform(rng, m, 0.0, 1.0);
  if (box) {
    qp.l = xf - width * uniform(rng, n, 0.1, 1.0);
    qp.u = xf + width * uniform(rng, n, 0.1, 1.0);
  } else {
    qp.l.resize(0);
    qp.u.resize(0);
  }
}

// ‖x‖ ~ 1e3–1e5 with H's eigenvalues in [1e-4, 1e-1]: ε = 1e-9 in the factor alone would leave a dual
// residual of ε‖x‖ ~ 1e-4. (Much larger norms put the gap's own rounding, eps·‖H‖‖x‖², above 1e-9.)
DenseQp largeNorm(std::mt19937& rng, int n) {
  DenseQp qp;
  const double scale = std::pow(10.0, uniform(rng, 1, 3.0, 5.0)[0]);
  const Eigen::MatrixXd Q = orthonormal(rng, n);
  const Eigen::VectorXd eig = uniform(rng, n, -4.0, -1.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  qp.H = Q * eig.asDiagonal() * Q.transpose();
  qp.g = -qp.H * (scale * gaussian(rng, n, 1));
  qp.A = gaussian(rng, n / 2, n);
  sidesAround(rng, qp, scale * gaussian(rng, n, 1), 0.3 * scale, true);
  return qp;
}

// H = 0 or rank 1: a linear program in a box with 2n two-sided rows (vertex solutions, often degenerate).
DenseQp lpLike(std::mt19937& rng, int n) {
  DenseQp qp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  if (rng() % 2) {
    const Eigen::VectorXd v = gaussian(rng, n, 1);
    qp.H = 1e-2 * v * v.transpose();
  }
  qp.g = gaussian(rng, n, 1);
  qp.A = gaussian(rng, 2 * n, n);
  sidesAround(rng, qp, gaussian(rng, n, 1), 1.0, true);
  return qp;
}

// H of rank n/4, a box and n rows.
DenseQp semidefinite(std::mt19937& rng, int n) {
  DenseQp qp;
  const Eigen::MatrixXd M = gaussian(rng, std::max(1, n / 4), n);
  qp.H = M.transpose() * M;
  qp.g = 3.0 * gaussian(rng, n, 1);
  qp.A = gaussian(rng, n, n);
  sidesAround(rng, qp, gaussian(rng, n, 1), 1.0, true);
  return qp;
}

// A well-posed problem in badly scaled units: rows and variables scaled by 10^[−3, 3].
DenseQp badlyScaled(std::mt19937& rng, int n) {
  DenseQp qp;
  const Eigen::MatrixXd M = gaussian(rng, n, n);
  const Eigen::MatrixXd H = M.transpose() * M / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd g = 3.0 * gaussian(rng, n, 1);
  const Eigen::MatrixXd A = gaussian(rng, n, n);
  const Eigen::VectorXd d_row = uniform(rng, n, -3.0, 3.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  const Eigen::VectorXd d_var = uniform(rng, n, -3.0, 3.0).unaryExpr([](double e) { return std::pow(10.0, e); });
  // x = D x̃: H̃ = D H D, g̃ = D g, Ã = R A D.
  qp.H = d_var.asDiagonal() * H * d_var.asDiagonal();
  qp.g = d_var.asDiagonal() * g;
  qp.A = d_row.asDiagonal() * A * d_var.asDiagonal();
  const Eigen::VectorXd xf = gaussian(rng, n, 1).cwiseQuotient(d_var);
  const Eigen::VectorXd ax = qp.A * xf;
  const Eigen::VectorXd w = uniform(rng, n, 0.0, 1.0);
  qp.lA = ax - d_row.cwiseProduct(w);
  qp.uA = ax + d_row.cwiseProduct(w);
  qp.l = xf - uniform(rng, n, 0.1, 1.0).cwiseQuotient(d_var);
  qp.u = xf + uniform(rng, n, 0.1, 1.0).cwiseQuotient(d_var);
  return qp;
}

// A known optimum x* with 1.5n rows through it (some with zero multipliers: weakly active), exact
// duplicates, nearly parallel copies (1e-10), zero rows (one a 0 = 0 equality), and bounds active at x*.
DenseQp degenerate(std::mt19937& rng, int n) {
  DenseQp qp;
  const bool pd = rng() % 2;
  const Eigen::MatrixXd M = gaussian(rng, pd ? n : n / 2, n);
  qp.H = M.transpose() * M / n;
  if (pd) qp.H.diagonal().array() += 0.1;
  const Eigen::VectorXd xs = gaussian(rng, n, 1);
  const int active = 3 * n / 2, dup = n / 4, parallel = n / 4, zero = 2;
  const int m = active + dup + parallel + zero;
  qp.A.setZero(m, n);
  qp.lA.setConstant(m, -kInf);
  qp.uA.setConstant(m, kInf);
  qp.A.topRows(active) = gaussian(rng, active, n);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < active; ++i) {
    qp.uA[i] = qp.A.row(i).dot(xs);
    qp.lA[i] = qp.uA[i] - 1.0 - uniform(rng, 1, 0.0, 1.0)[0];
    if (i < n / 2) y[i] = uniform(rng, 1, 0.1, 1.0)[0];  // strictly active; the others weakly
  }
  for (int i = 0; i < dup; ++i) {
    const int src = static_cast<int>(rng() % active), row = active + i;
    const double factor = (rng() % 2) ? 1.0 : 3.0;
    qp.A.row(row) = factor * qp.A.row(src);
    qp.uA[row] = factor * qp.uA[src];
    qp.lA[row] = factor * qp.lA[src];
  }
  for (int i = 0; i < parallel; ++i) {
    const int src = static_cast<int>(rng() % active), row = active + dup + i;
    qp.A.row(row) = qp.A.row(src) + 1e-10 * gaussian(rng, 1, n);
    qp.uA[row] = qp.A.row(row).dot(xs) + 1e-12;  // x* meets it; it does not cut x* off
    qp.lA[row] = qp.uA[row] - 2.0;
  }
  const int z0 = active + dup + parallel;
  qp.lA[z0] = -1.0;  // 0 in [−1, 1]
  qp.uA[z0] = 1.0;
  qp.lA[z0 + 1] = qp.uA[z0 + 1] = 0.0;  // 0 = 0
  // Bounds: a quarter active at x* (lower, z ≤ 0), the rest loose.
  qp.l = xs - uniform(rng, n, 0.5, 1.0);
  qp.u = xs + uniform(rng, n, 0.5, 1.0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n / 4; ++j) {
    qp.l[j] = xs[j];
    z[j] = -uniform(rng, 1, 0.1, 1.0)[0];
  }
  qp.g = -qp.H * xs - qp.A.transpose() * y - z;  // H x* + g + Aᵀy + z = 0
  return qp;
}

// Feasible-looking pieces whose combination is empty: r₃ = r₁ + r₂ with r₁x ≤ 0, r₂x ≤ 0, r₃x ≥ 1; or a row
// Σx ≥ 1 + Σu over a box.
DenseQp infeasible(std::mt19937& rng, int n) {
  DenseQp qp = semidefinite(rng, n);
  const int m = qp.m();
  qp.A.conservativeResize(m + 3, n);
  qp.lA.conservativeResize(m + 3);
  qp.uA.conservativeResize(m + 3);
  if (rng() % 2) {
    qp.A.row(m) = gaussian(rng, 1, n);
    qp.A.row(m + 1) = gaussian(rng, 1, n);
    qp.A.row(m + 2) = qp.A.row(m) + qp.A.row(m + 1);
    qp.lA.segment(m, 2).setConstant(-kInf);
    qp.uA.segment(m, 2).setZero();
    qp.lA[m + 2] = 1.0;
    qp.uA[m + 2] = kInf;
  } else {
    qp.A.bottomRows(3).setZero();
    qp.A.row(m).setOnes();
    qp.lA[m] = qp.u.sum() + 1e-3;
    qp.uA[m] = kInf;
    qp.lA.tail(2).setConstant(-1.0);
    qp.uA.tail(2).setConstant(1.0);
  }
  return qp;
}
}  // namespace

std::vector<SuiteQp> hardQpSuite(unsigned seed, int count, int max_n) {
  std::mt19937 rng(seed);
  std::vector<SuiteQp> suite;
  for (int k = 0; k < count; ++k) {
    auto size = [&] { return 10 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, max_n - 9))); };
    suite.push_back({"large_norm", largeNorm(rng, size()), true});
    suite.push_back({"lp_like", lpLike(rng, size()), true});
    suite.push_back({"semidefinite", semidefinite(rng, size()), true});
    suite.push_back({"badly_scaled", badlyScaled(rng, size()), true});
    suite.push_back({"degenerate", degenerate(rng, size()), true});
    suite.push_back({"infeasible", infeasible(rng, size()), false});
  }
  return suite;
}

Residuals judge(const DenseQp& qp, const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& z) {
  Residuals r;
  const Eigen::VectorXd ax = qp.A * x;
  auto violation = [](double v, double lo, double hi) { return std::max({0.0, lo - v, v - hi}); };
  for (int i = 0; i < qp.m(); ++i) r.primal = std::max(r.primal, violation(ax[i], qp.lA[i], qp.uA[i]));
  for (Eigen::Index j = 0; j < qp.l.size(); ++j) r.primal = std::max(r.primal, violation(x[j], qp.l[j], qp.u[j]));
  Eigen::VectorXd stationarity = qp.H * x + qp.g + qp.A.transpose() * y;
  if (qp.l.size() > 0) stationarity += z;
  r.dual = stationarity.lpNorm<Eigen::Infinity>();
  // Support terms, summed in long double (the gap is a difference of terms as large as xᵀHx); a
  // multiplier against a missing side is an infinite gap.
  auto support = [](double m, double lo, double hi) -> long double {
    if (m > 0) return hi == kInf ? kInf : static_cast<long double>(m) * hi;
    if (m < 0) return lo == -kInf ? kInf : static_cast<long double>(m) * lo;
    return 0.0L;
  };
  long double gap = 0.0L;  // xᵀHx + gᵀx
  for (int i = 0; i < qp.n(); ++i) {
    long double row = qp.g[i];
    for (int j = 0; j < qp.n(); ++j) row += static_cast<long double>(qp.H(i, j)) * x[j];
    gap += row * x[i];
  }
  for (int i = 0; i < qp.m(); ++i) gap += support(y[i], qp.lA[i], qp.uA[i]);
  for (Eigen::Index j = 0; j < qp.l.size(); ++j) gap += support(z[j], qp.l[j], qp.u[j]);
  r.gap = static_cast<double>(gap < 0 ? -gap : gap);
  return r;
}

FarkasCheck farkasCheck(const DenseQp& qp, const Eigen::VectorXd& y, const Eigen::VectorXd& z) {
  FarkasCheck c;
  auto support = [](long double m, double lo, double hi) -> long double {
    if (m > 0) return hi == kInf ? kInf : m * hi;
    if (m < 0) return lo == -kInf ? kInf : m * lo;
    return 0.0L;
  };
  long double sigma = 0.0L, worst = 0.0L;
  for (int j = 0; j < qp.n(); ++j) {
    long double w = qp.l.size() > 0 ? static_cast<long double>(z[j]) : 0.0L;
    for (int i = 0; i < qp.m(); ++i) w += static_cast<long double>(qp.A(i, j)) * y[i];
    worst = std::max(worst, w < 0 ? -w : w);
  }
  for (int i = 0; i < qp.m(); ++i) sigma += support(y[i], qp.lA[i], qp.uA[i]);
  for (Eigen::Index j = 0; j < qp.l.size(); ++j) sigma += support(z[j], qp.l[j], qp.u[j]);
  c.residual = static_cast<double>(worst);
  c.support = static_cast<double>(sigma);
  c.least_norm = c.support >= 0 ? 0.0 : worst == 0 ? kInf : static_cast<double>(-sigma / worst);
  return c;
}

DenseQp walkingMpcQp(int N, int variant, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  const double T = 0.1, h = 0.8, g = 9.81;
  Eigen::Matrix3d A;
  A << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
  const Eigen::Vector3d B(T * T * T / 6, T * T / 2, T);
  const Eigen::RowVector3d C(1, 0, -h / g);
  std::vector<Eigen::Matrix3d> power(static_cast<std::size_t>(N) + 1, Eigen::Matrix3d::Identity());
  for (int k = 1; k <= N; ++k) power[static_cast<std::size_t>(k)] = A * power[static_cast<std::size_t>(k) - 1];
  Eigen::MatrixXd Pzs(N, 3), Pzu = Eigen::MatrixXd::Zero(N, N);
  for (int k = 0; k < N; ++k) {
    Pzs.row(k) = C * power[static_cast<std::size_t>(k) + 1];
    for (int j = 0; j <= k; ++j) Pzu(k, j) = C * power[static_cast<std::size_t>(k - j)] * B;
  }
  const int n = 2 * N;
  const double alpha = 1e-6 * (1 + 10 * U(rng));
  DenseQp qp;
  qp.H = Eigen::MatrixXd::Zero(n, n);
  qp.H.topLeftCorner(N, N) = alpha * Eigen::MatrixXd::Identity(N, N) + Pzu.transpose() * Pzu;
  qp.H.bottomRightCorner(N, N) = qp.H.topLeftCorner(N, N);
  const Eigen::Vector3d x0(0.05 * (U(rng) - 0.5), 0.2 * (U(rng) - 0.5), 0), y0(0.05 * (U(rng) - 0.5), 0.2 * (U(rng) - 0.5), 0);
  Eigen::VectorXd zx(N), zy(N);
  for (int k = 0; k < N; ++k) {
    const int step = (k + variant) / 8;  // a footstep every 0.8 s, alternating sides
    zx[k] = 0.2 * step;
    zy[k] = step % 2 ? 0.1 : -0.1;
  }
  qp.g.resize(n);
  qp.g << Pzu.transpose() * (Pzs * x0 - zx), Pzu.transpose() * (Pzs * y0 - zy);
  if (variant % 2) qp.g *= 3.0;  // tracking a reference beyond the support: many rows active
  qp.A = Eigen::MatrixXd::Zero(n, n);
  qp.A.topLeftCorner(N, N) = Pzu;
  qp.A.bottomRightCorner(N, N) = Pzu;
  qp.lA.resize(n);
  qp.uA.resize(n);
  for (int k = 0; k < N; ++k) {
    const double sx = Pzs.row(k) * x0, sy = Pzs.row(k) * y0;
    qp.lA[k] = zx[k] - 0.1 - sx;
    qp.uA[k] = zx[k] + 0.1 - sx;
    qp.lA[N + k] = zy[k] - 0.05 - sy + 0.02 * U(rng);
    qp.uA[N + k] = zy[k] + 0.05 - sy - 0.02 * U(rng);
  }
  return qp;
}

}  // namespace mot::testing

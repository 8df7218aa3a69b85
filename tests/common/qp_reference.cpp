#include "common/qp_reference.h"

#include <optimization.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include "mot/common/math.h"

namespace mot::testing {
namespace {
using mot::kInf;

double toAlglib(double v) { return v == kInf ? alglib::fp_posinf : (v == -kInf ? alglib::fp_neginf : v); }
}  // namespace

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) M(i, j) = normal(rng);
  return M;
}

double KktError::worst() const { return std::max({stationarity, primal, dual, complementarity}); }

double qpObjective(const DenseQp& qp, const Eigen::VectorXd& x) { return 0.5 * x.dot(qp.H * x) + qp.g.dot(x); }

DenseQp randomQp(std::mt19937& rng, int n, QpKind kind, bool strictly_pd) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::uniform_int_distribution<int> coin(0, 1);
  DenseQp qp;
  // H = MᵀM (+ δI): full rank or rank n/2.
  const int hrank = strictly_pd ? n : std::max(1, n / 2);
  Eigen::MatrixXd M = gaussian(rng, hrank, n);
  qp.H = M.transpose() * M / n;
  if (strictly_pd) qp.H.diagonal().array() += 0.1;
  qp.g = gaussian(rng, n, 1) * 2.0;

  int m = 0;
  switch (kind) {
    case QpKind::EqualityOnly: m = 1 + static_cast<int>(uni(rng) * (n - 1)); break;
    case QpKind::BoundsOnly: m = 0; break;
    default: m = 1 + static_cast<int>(uni(rng) * 2 * n); break;
  }
  if (kind == QpKind::RankDeficient) {
    const int rank = std::max(1, std::min(m, n) / 2);
    qp.A = gaussian(rng, m, rank) * gaussian(rng, rank, n);
  } else {
    qp.A = gaussian(rng, m, n);
  }
  if (kind == QpKind::Duplicated && m > 1) {
    for (int i = 0; i < m / 3; ++i) {
      const int src = static_cast<int>(uni(rng) * m), dst = static_cast<int>(uni(rng) * m);
      qp.A.row(dst) = qp.A.row(src) * (coin(rng) ? 1.0 : 2.0);
    }
  }
  // A feasible point x0, the sides placed around A x0.
  Eigen::VectorXd x0 = gaussian(rng, n, 1);
  const bool need_bounds = kind == QpKind::BoundsOnly || !strictly_pd || coin(rng);
  if (need_bounds) {
    qp.l.resize(n);
    qp.u.resize(n);
    for (int i = 0; i < n; ++i) {
      qp.l[i] = x0[i] - uni(rng) * 1.5;
      qp.u[i] = x0[i] + uni(rng) * 1.5;
      if (kind == QpKind::Degenerate && uni(rng) < 0.2) qp.u[i] = qp.l[i] = x0[i];  // fixed variables
      if (strictly_pd && uni(rng) < 0.1) qp.l[i] = -kInf;
      if (strictly_pd && uni(rng) < 0.1) qp.u[i] = kInf;
    }
  }
  const Eigen::VectorXd Ax = qp.A * x0;
  qp.lA.resize(m);
  qp.uA.resize(m);
  for (int i = 0; i < m; ++i) {
    const double r = uni(rng);
    if (kind == QpKind::EqualityOnly || (kind == QpKind::Degenerate && r < 0.3) ||
        ((kind == QpKind::RankDeficient || kind == QpKind::Duplicated || kind == QpKind::Mixed) && r < 0.15)) {
      qp.lA[i] = qp.uA[i] = Ax[i];
    } else if (kind == QpKind::Degenerate && r < 0.6) {
      qp.lA[i] = Ax[i];  // active at x0 from one side: degenerate vertices
      qp.uA[i] = coin(rng) ? kInf : Ax[i] + uni(rng);
    } else {
      qp.lA[i] = r < 0.7 ? Ax[i] - uni(rng) : -kInf;
      qp.uA[i] = r > 0.4 ? Ax[i] + uni(rng) : kInf;
    }
  }
  return qp;
}

KktError kktError(const DenseQp& qp, double regularization, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                  const Eigen::VectorXd& z) {
  KktError e;
  const int n = qp.n(), m = qp.m();
  const Eigen::VectorXd Hx = qp.H * x + regularization * x;
  const Eigen::VectorXd Aty = qp.A.transpose() * y;
  const Eigen::VectorXd grad = Hx + qp.g + Aty + z;
  const double scale = 1.0 + Hx.lpNorm<Eigen::Infinity>() + qp.g.lpNorm<Eigen::Infinity>() +
                       Aty.lpNorm<Eigen::Infinity>() + z.lpNorm<Eigen::Infinity>();
  e.stationarity = grad.lpNorm<Eigen::Infinity>() / scale;
  auto side = [&](double value, double lo, double hi, double mult) {
    const double sl = std::max(1.0, std::isfinite(lo) ? std::abs(lo) : 0.0);
    const double su = std::max(1.0, std::isfinite(hi) ? std::abs(hi) : 0.0);
    if (std::isfinite(lo)) e.primal = std::max(e.primal, (lo - value) / sl);
    if (std::isfinite(hi)) e.primal = std::max(e.primal, (value - hi) / su);
    // mult < 0 pushes up from the lower side, > 0 down from the upper side.
    if (mult < 0) {
      if (!std::isfinite(lo)) e.dual = std::max(e.dual, -mult);
      else e.complementarity = std::max(e.complementarity, -mult * std::abs(value - lo) / sl);
    } else if (mult > 0) {
      if (!std::isfinite(hi)) e.dual = std::max(e.dual, mult);
      else e.complementarity = std::max(e.complementarity, mult * std::abs(value - hi) / su);
    }
  };
  const Eigen::VectorXd Ax = qp.A * x;
  for (int i = 0; i < m; ++i) side(Ax[i], qp.lA[i], qp.uA[i], y[i]);
  if (qp.l.size() == n)
    for (int i = 0; i < n; ++i) side(x[i], qp.l[i], qp.u[i], z[i]);
  else
    e.dual = std::max(e.dual, z.size() ? z.lpNorm<Eigen::Infinity>() : 0.0);
  return e;
}

bool alglibSolve(const DenseQp& qp, Eigen::VectorXd& x, double* objective) {
  const int n = qp.n(), m = qp.m();
  try {
    alglib::minqpstate state;
    alglib::minqpreport report;
    alglib::minqpcreate(n, state);
    alglib::real_2d_array H;
    H.setlength(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) H(i, j) = qp.H(i, j);
    alglib::minqpsetquadraticterm(state, H, false);
    alglib::real_1d_array g;
    g.setlength(n);
    for (int i = 0; i < n; ++i) g[i] = qp.g[i];
    alglib::minqpsetlinearterm(state, g);
    if (qp.l.size() == n) {
      alglib::real_1d_array l, u;
      l.setlength(n);
      u.setlength(n);
      for (int i = 0; i < n; ++i) {
        l[i] = toAlglib(qp.l[i]);
        u[i] = toAlglib(qp.u[i]);
      }
      alglib::minqpsetbc(state, l, u);
    }
    if (m > 0) {
      alglib::real_2d_array A;
      alglib::real_1d_array al, au;
      A.setlength(m, n);
      al.setlength(m);
      au.setlength(m);
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < n; ++j) A(i, j) = qp.A(i, j);
        al[i] = toAlglib(qp.lA[i]);
        au[i] = toAlglib(qp.uA[i]);
      }
      alglib::minqpsetlc2dense(state, A, al, au, m);
    }
    alglib::minqpsetscaleautodiag(state);
    alglib::minqpsetalgodenseipm(state, 1e-12);
    alglib::minqpoptimize(state);
    alglib::real_1d_array xs;
    alglib::minqpresults(state, xs, report);
    if (report.terminationtype <= 0) return false;
    x.resize(n);
    for (int i = 0; i < n; ++i) x[i] = xs[i];
  } catch (const alglib::ap_error&) {
    return false;
  }
  if (objective) *objective = qpObjective(qp, x);
  return true;
}

}  // namespace mot::testing

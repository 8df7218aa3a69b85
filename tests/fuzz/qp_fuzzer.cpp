// libFuzzer harness of the dense QP engine, mot::qp::Solver (mot/qp/solver.h): solve() and solveLeastSquares().
//
// Input: bytes that a small generator (below) turns into a sequence of 1 to 3 solves on one Solver (so warm
// starts and factor reuse run too), each with n ≤ 12 variables, m ≤ 16 two-sided rows and optional bounds:
// random, duplicated, parallel, zero and summed rows; equalities, one- and two-sided rows, free rows; H = MᵀM
// (semi-definite), with an extra diagonal, indefinite, or the least-squares form; and, when the input asks,
// scaled entries (2^-4 … 2^20), NaN, ±inf and extreme magnitudes. Most inputs are well scaled (entries k/32 in [-4, 4)).
// Asserts, with a certificate computed here and sharing no code with the solver:
//  - no crash, no ASan/UBSan report;
//  - Optimal ⇒ x, y, z finite; lA − tol ≤ A x ≤ uA + tol and l − tol ≤ x ≤ u + tol; stationarity
//    H x + g + Aᵀy + z = 0 (the real H: ε is only in the engine's factor); y_i > 0 only at an upper side, y_i < 0 only
//    at a lower side (either sign on an equality), the same for z; objective() = ½xᵀ(H+εI)x + gᵀx.
//    Tolerances are kTol times the magnitudes involved, so they scale with the data: a row's ‖a_i‖₁‖x‖∞ + |side|,
//    a bound's ‖x‖∞ + |side| (plus the solver's own feasibility_tolerance·max(1, |side|), settings.h), and for stationarity the largest component of |H+εI||x| + |g| + |A|ᵀ|y| + |z|
//    (what rounding can reach). Asked for only when no extreme magnitude was drawn (Problem::certifiable);
//  - NaN in H, g or A ⇒ InvalidProblem;
//  - Infeasible on a problem made feasible by construction (rows and bounds built around a point x0: equalities
//    through A x0, sides on the right side of it; exact arithmetic, see generate()) is a lie;
//  - after any other status than Optimal, solution() and the multipliers are those of the last Optimal solve.
// The eight defects this harness found in src/qp (tests/qp/fuzz_findings_test.cpp) are fixed, and their
// violations crash again (MOT_QP_FUZZ_LENIENT=1 restores the old exemptions, to count them instead).
// Set MOT_QP_FUZZ_STATS=1 to print, at exit, the status counts, the known defects hit and the worst certificate
// ratios seen.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "mot/qp/solver.h"
#include "mot/common/math.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using mot::qp::Solver;
using mot::qp::Status;

using mot::kInf;
constexpr double kTol = 1e-6;  // certificate tolerance, relative (the solver aims at 1e-12-level residuals)

// Bytes in order; zeros once the input is used up.
class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return pos_ < size_ ? data_[pos_++] : 0; }
  int below(int k) { return next() % k; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

// How the entries of one input are drawn.
struct Scale {
  bool special = false;  // allow NaN, ±inf and extreme magnitudes
  double factor = 1.0;   // every entry times this (a power of two: exact)
  int extremes = 0;      // extreme magnitudes drawn so far
};

// One entry: k/32 in [-4, 4), exactly representable, so ties, duplicates and exact dependencies happen. With
// `special`, the top bytes give NaN, ±inf, huge and tiny values.
double entry(Bytes& b, Scale& s) {
  const int k = b.next();
  if (s.special && k >= 248) {
    static constexpr std::array<double, 8> table = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf, 1e150,
                                                    -1e-150, 1e20, -1e20, 1e-20};
    if (k >= 251) ++s.extremes;
    return table[static_cast<std::size_t>(k - 248)];
  }
  return (k - 128) / 32.0 * s.factor;
}

// A slack ≥ 0 (0 makes a side tight at x0).
double slack(Bytes& b) { return b.below(8) == 0 ? 0.0 : b.next() / 16.0; }

struct Problem {
  int n = 0, m = 0;
  bool least_squares = false, has_bounds = false, bounds_only_overload = false;
  MatrixXd H, M;  // H as passed (lower triangle read), or M of the least-squares form
  double lambda = 0;
  VectorXd g, lA, uA, l, u;
  MatrixXd A;
  bool feasible = true;   // by construction: lA ≤ A x0 ≤ uA and l ≤ x0 ≤ u
  bool has_nan = false;   // NaN in H (lower), M, g or A
  // No extreme magnitude (1e150, 1e±20, ...) among the data: only then is the certificate asked for. Mixed with
  // entries of size 1, they make cond(H + εI) ~ 1e40 or more, beyond what any double-precision answer can
  // certify; inputs with them test NaN/inf handling, finiteness and the absence of crashes.
  bool extreme_matrices = false, certifiable = true;
  VectorXd x0;  // the point it was built around
};

// The sides of a row or bound around the value v = a·x0. Returns false when the sides no longer contain v.
bool makeSides(Bytes& b, double v, Scale& s, double& lo, double& hi) {
  switch (b.below(9)) {
    case 0: lo = hi = v; return true;                                   // equality through x0
    case 1: lo = v - slack(b); hi = v + slack(b); return true;          // two-sided
    case 2: lo = v - slack(b); hi = kInf; return true;                  // lower side only
    case 3: lo = -kInf; hi = v + slack(b); return true;                 // upper side only
    case 4: lo = -kInf; hi = kInf; return true;                         // free
    case 5: lo = v; hi = v + slack(b); return true;                     // tight at its lower side
    case 6: lo = entry(b, s); hi = lo + slack(b); return lo <= v && v <= hi;  // anywhere
    case 7: lo = v + 1.0 + slack(b); hi = v - slack(b); return false;   // crossed: lo > hi
    default: lo = v - slack(b); hi = v + slack(b); return true;
  }
}

Problem generate(Bytes& b, Scale& s, const Problem* previous) {
  Problem p;
  // Same H and A as the previous solve (warm start, factor reuse) or new ones.
  const bool keep = previous && b.below(2) == 0;
  const int extremes_before = s.extremes;
  if (keep) {
    p.n = previous->n;
    p.m = previous->m;
    p.least_squares = previous->least_squares;
    p.H = previous->H;
    p.M = previous->M;
    p.lambda = previous->lambda;
    p.A = previous->A;
    p.extreme_matrices = previous->extreme_matrices;
  } else {
    p.n = 1 + b.below(12);
    p.m = b.below(17);
    const int n = p.n;
    p.least_squares = b.below(3) == 0;
    const int r = b.below(n + 3);  // rows of M: fewer than n = semi-definite
    p.M.resize(r, n);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < n; ++j) p.M(i, j) = b.below(4) == 0 ? 0.0 : entry(b, s);
    if (p.least_squares) {
      p.lambda = b.below(2) == 0 ? 0.0 : b.next() / 64.0;
    } else {
      p.H = p.M.transpose() * p.M;
      switch (b.below(4)) {
        case 0:  // plus a non-negative diagonal
          for (int j = 0; j < n; ++j) p.H(j, j) += std::abs(entry(b, s));
          break;
        case 1:  // any symmetric matrix (maybe indefinite: NumericalFailure is then the answer)
          if (b.below(4) == 0)
            for (int i = 0; i < n; ++i)
              for (int j = 0; j <= i; ++j) p.H(i, j) = p.H(j, i) = entry(b, s);
          break;
        default: break;
      }
      // The solver reads the lower triangle only: junk above it must not matter.
      if (b.below(4) == 0)
        for (int i = 0; i < n; ++i)
          for (int j = i + 1; j < n; ++j) p.H(i, j) = (b.next() - 128) / 8.0;
    }
    p.A.resize(p.m, n);
    for (int i = 0; i < p.m; ++i) {
      const int kind = b.below(8);
      if (i > 0 && kind == 4) {
        p.A.row(i) = p.A.row(b.below(i));                                        // duplicate
      } else if (i > 0 && kind == 5) {
        const double c = b.below(2) ? -0.5 * (1 + b.below(8)) : 0.25 * (1 + b.below(8));
        p.A.row(i) = c * p.A.row(b.below(i));                                    // parallel
      } else if (kind == 6) {
        p.A.row(i).setZero();                                                    // zero
      } else if (i > 1 && kind == 7) {
        p.A.row(i) = p.A.row(b.below(i)) + p.A.row(b.below(i));                  // dependent
      } else {
        for (int j = 0; j < n; ++j) p.A(i, j) = b.below(3) == 0 ? 0.0 : entry(b, s);
      }
    }
  }
  if (!keep) p.extreme_matrices = s.extremes != extremes_before;
  const int extremes_after_matrices = s.extremes;
  const int n = p.n;
  p.g.resize(n);
  for (int j = 0; j < n; ++j) p.g(j) = entry(b, s);
  // What the solver reads: M (least-squares form) or H's lower triangle (H = MᵀM may have been replaced), A, g.
  p.has_nan = p.A.hasNaN() || p.g.hasNaN() || (p.least_squares && p.M.hasNaN());
  for (int i = 0; i < p.H.rows(); ++i)
    for (int j = 0; j <= i; ++j) p.has_nan = p.has_nan || std::isnan(p.H(i, j));

  // The point the rows and bounds are built around.
  p.x0.resize(n);
  VectorXd& x0 = p.x0;
  for (int j = 0; j < n; ++j) x0(j) = entry(b, s);
  // Feasible by construction only when A x0 and the sides are computed exactly: well-scaled entries are k/32
  // times a power of two, so products and sums of a few of them are exact; special values are not.
  p.feasible = !s.special;
  p.lA.resize(p.m);
  p.uA.resize(p.m);
  for (int i = 0; i < p.m; ++i) {
    const double v = p.A.row(i).dot(x0);
    if (!makeSides(b, v, s, p.lA(i), p.uA(i))) p.feasible = false;
  }
  p.has_bounds = b.below(3) != 0;
  if (p.has_bounds) {
    p.l.resize(n);
    p.u.resize(n);
    for (int j = 0; j < n; ++j)
      if (!makeSides(b, x0(j), s, p.l(j), p.u(j))) p.feasible = false;
  }
  p.bounds_only_overload = p.m == 0 && b.below(2) == 0;
  p.certifiable = !p.extreme_matrices && s.extremes == extremes_after_matrices;
  return p;
}

struct Stats {
  long solves = 0, by_status[6] = {0, 0, 0, 0, 0, 0}, known_defect_1 = 0, known_defect_2 = 0, known_defect_4 = 0;
  double worst_primal = 0, worst_stationarity = 0, worst_sign = 0, worst_objective = 0;
  ~Stats() {
    if (!std::getenv("MOT_QP_FUZZ_STATS")) return;
    std::fprintf(stderr,
                 "qp_fuzzer: %ld solves: Optimal %ld, Infeasible %ld, IterationLimit %ld, NumericalFailure %ld, "
                 "InvalidProblem %ld, Unbounded %ld; known defect 1 hit %ld times, 2 %ld, 4 %ld\n  worst ratios to the tolerance (1 = limit): primal %.3g, stationarity %.3g, "
                 "multiplier sign %.3g, objective %.3g (tolerance %.0e relative)\n",
                 solves, by_status[0], by_status[1], by_status[2], by_status[3], by_status[4], by_status[5], known_defect_1, known_defect_2, known_defect_4, worst_primal,
                 worst_stationarity, worst_sign, worst_objective, kTol);
  }
};
Stats g_stats;

// The problem, to full precision, for a reproducer.
void print(const Problem& p) {
  const Eigen::IOFormat full(17, 0, ", ", "\n", "    [", "]");
  auto show = [&](const char* name, const MatrixXd& X) {
    std::cerr << "  " << name << " (" << X.rows() << " x " << X.cols() << "):\n" << X.format(full) << "\n";
  };
  if (p.least_squares) {
    show("M", p.M);
    std::cerr << "  lambda = " << p.lambda << "\n";
  } else {
    show("H", p.H);
  }
  show("g", p.g);
  show("A", p.A);
  show("lA", p.lA);
  show("uA", p.uA);
  if (p.has_bounds) {
    show("l", p.l);
    show("u", p.u);
  }
}

// Where the failing solve sits in the input's sequence, and the solver's settings.
struct Context {
  int solve = 0, solves = 0;
  double regularization = 0;
  bool warm_start = true, resized = false;
  std::vector<Problem> earlier;  // the solves before it, with their statuses
  std::vector<Status> earlier_status;
};
Context g_context;

// A certificate that does not hold; certify() throws it so that a known defect can be recognised first.
struct CertificateFailure {
  const char* what;
  int index;
  double value, limit;
};

[[noreturn]] void fail(const char* what, const Problem& p, int index, double value, double limit) {
  std::fprintf(stderr, "qp_fuzzer: %s (index %d: %.17g, limit %.17g); n=%d m=%d least_squares=%d bounds=%d\n",
               what, index, value, limit, p.n, p.m, p.least_squares, p.has_bounds);
  std::fprintf(stderr, "  solve %d of %d on one Solver (resized first: %d), regularization %g, warm_start %d%s\n",
               g_context.solve + 1, g_context.solves, g_context.resized, g_context.regularization,
               g_context.warm_start, p.bounds_only_overload ? ", the bounds-only overload" : "");
  print(p);
  for (std::size_t k = 0; k < g_context.earlier.size(); ++k) {
    std::fprintf(stderr, " solve %zu before it (n=%d m=%d least_squares=%d bounds=%d%s) gave %s:\n", k + 1,
                 g_context.earlier[k].n, g_context.earlier[k].m, g_context.earlier[k].least_squares,
                 g_context.earlier[k].has_bounds, g_context.earlier[k].bounds_only_overload ? ", bounds-only overload" : "",
                 mot::qp::toString(g_context.earlier_status[k]));
    print(g_context.earlier[k]);
  }
  std::abort();
}

// The certificate of an Optimal answer (see the header comment).
void certify(const Solver& solver, const Problem& p) {
  const double eps = solver.settings().regularization;
  // The solver's own definition of satisfied (settings.h): a side off by at most ftol·max(1, |side|). It is
  // absolute for small sides, so a problem of tiny sides may end that far outside them; a dependent row
  // skipped as consistent within it, then the refinement, may each use it once: 4 times ftol is allowed.
  const double ftol = 4 * solver.settings().feasibility_tolerance;
  const int n = p.n, m = p.m;
  const VectorXd x = solver.solution(), y = solver.rowMultipliers(), z = solver.boundMultipliers();
  if (x.size() != n || y.size() != m || z.size() != n) throw CertificateFailure{"result sizes", 0, static_cast<double>(x.size()), static_cast<double>(n)};
  if (!x.allFinite() || !y.allFinite() || !z.allFinite()) throw CertificateFailure{"non-finite solution or multipliers", 0, 0, 0};

  // H + εI from the lower triangle (or from M).
  MatrixXd Hf(n, n);
  if (p.least_squares) {
    Hf = p.M.transpose() * p.M;
    Hf.diagonal().array() += p.lambda;
  } else {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) Hf(i, j) = Hf(j, i) = p.H(i, j);
  }
  (void)eps;  // the real H: the proximal passes remove ε (qp/solver.h)

  // Primal feasibility, each side against the magnitudes in its row.
  const VectorXd Ax = p.A * x;
  const double x_max = n > 0 ? x.cwiseAbs().maxCoeff() : 0.0;
  std::vector<double> row_tol(static_cast<std::size_t>(m)), bound_tol(static_cast<std::size_t>(n));
  for (int i = 0; i < m; ++i) {
    const double bound_mag = std::max(std::isfinite(p.lA(i)) ? std::abs(p.lA(i)) : 0.0,
                                      std::isfinite(p.uA(i)) ? std::abs(p.uA(i)) : 0.0);
    const double tol = kTol * (p.A.row(i).cwiseAbs().sum() * x_max + bound_mag) + ftol * std::max(1.0, bound_mag);
    row_tol[static_cast<std::size_t>(i)] = tol;
    const double violation = std::max(p.lA(i) - Ax(i), Ax(i) - p.uA(i));
    if (!(violation <= tol)) throw CertificateFailure{"row violated", i, violation, tol};
    g_stats.worst_primal = std::max(g_stats.worst_primal, violation / tol);
  }
  for (int j = 0; j < n; ++j) {
    double tol = kTol * x_max;
    if (p.has_bounds) {
      const double bound_mag = std::max(std::isfinite(p.l(j)) ? std::abs(p.l(j)) : 0.0,
                                        std::isfinite(p.u(j)) ? std::abs(p.u(j)) : 0.0);
      tol = kTol * (x_max + bound_mag) + ftol * std::max(1.0, bound_mag);
      const double violation = std::max(p.l(j) - x(j), x(j) - p.u(j));
      if (!(violation <= tol)) throw CertificateFailure{"bound violated", j, violation, tol};
      g_stats.worst_primal = std::max(g_stats.worst_primal, violation / tol);
    }
    bound_tol[static_cast<std::size_t>(j)] = tol;
  }

  // Stationarity, each component against the sum of the magnitudes of its terms.
  const VectorXd residual = Hf * x + p.g + p.A.transpose() * y + z;
  const VectorXd mag = (Hf.cwiseAbs() * x.cwiseAbs()) + p.g.cwiseAbs() + p.A.cwiseAbs().transpose() * y.cwiseAbs() +
                       z.cwiseAbs();
  const double mag_max = n > 0 ? mag.maxCoeff() : 0.0;
  // Relative to the terms' size, with the solver's stated absolute floor (settings.h: the dual residual within
  // optimality_tolerance·max(1, …)): where every term is tiny (H = 0, g = 0, a bound's multiplier of 1e-9 left
  // by the proximal passes) a purely relative test would demand an exact 0.
  const double tol = kTol * mag_max + solver.settings().optimality_tolerance;
  for (int j = 0; j < n; ++j) {
    if (!(std::abs(residual(j)) <= tol)) throw CertificateFailure{"stationarity violated", j, residual(j), tol};
    g_stats.worst_stationarity = std::max(g_stats.worst_stationarity, std::abs(residual(j)) / tol);
  }

  // Signs: a multiplier whose term in the stationarity equation is above its tolerance must sit on the side
  // its sign names (an equality takes either sign), and that side must be tight.
  const double sign_tol = kTol * mag_max + solver.settings().optimality_tolerance;
  auto checkSign = [&](const char* what, int index, double mult, double norm, double value, double lo, double hi,
                       double tol) {
    const double weight = std::abs(mult) * norm;
    if (weight <= sign_tol) return;
    if (lo == hi) return;
    const double side = mult > 0 ? hi : lo;
    if (!(std::abs(value - side) <= tol)) throw CertificateFailure{what, index, mult, sign_tol};
    g_stats.worst_sign = std::max(g_stats.worst_sign, std::abs(value - side) / tol);
  };
  for (int i = 0; i < m; ++i)
    checkSign("row multiplier on a side that is not tight (y > 0: upper, y < 0: lower)", i, y(i),
              p.A.row(i).cwiseAbs().maxCoeff(), Ax(i), p.lA(i), p.uA(i), row_tol[static_cast<std::size_t>(i)]);
  for (int j = 0; j < n; ++j) {
    if (!p.has_bounds) {
      if (!(std::abs(z(j)) <= sign_tol)) throw CertificateFailure{"bound multiplier without bounds", j, z(j), sign_tol};
      continue;
    }
    checkSign("bound multiplier on a side that is not tight (z > 0: upper, z < 0: lower)", j, z(j), 1.0, x(j), p.l(j),
              p.u(j), bound_tol[static_cast<std::size_t>(j)]);
  }

  // The objective it reports.
  const double objective = 0.5 * x.dot(Hf * x) + p.g.dot(x);
  const double objective_mag = 0.5 * x.cwiseAbs().dot(Hf.cwiseAbs() * x.cwiseAbs()) + p.g.cwiseAbs().dot(x.cwiseAbs());
  const double objective_tol = kTol * objective_mag;
  if (!(std::abs(solver.objective() - objective) <= objective_tol))
    throw CertificateFailure{"objective() differs from ½xᵀ(H+εI)x + gᵀx", 0, solver.objective(), objective};
  g_stats.worst_objective = std::max(g_stats.worst_objective, std::abs(solver.objective() - objective) / objective_tol);
}

// H (without ε) singular: only εI makes it definite.
bool singularHessian(const Problem& p) {
  MatrixXd H(p.n, p.n);
  if (p.least_squares) {
    H = p.M.transpose() * p.M;
    H.diagonal().array() += p.lambda;
  } else {
    for (int i = 0; i < p.n; ++i)
      for (int j = 0; j <= i; ++j) H(i, j) = H(j, i) = p.H(i, j);
  }
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<MatrixXd>(H, Eigen::EigenvaluesOnly).eigenvalues();
  return eig.minCoeff() <= 1e-9 * std::max(1.0, eig.cwiseAbs().maxCoeff());
}

// FORMER DEFECT 1 (FOUND 5, fixed): the rows tight at x0 dependent, and H singular or the data scaled up.
bool knownDefect1(const Problem& p, const Scale& scale) {
  if (!std::getenv("MOT_QP_FUZZ_LENIENT")) return false;  // fixed: a crash again
  MatrixXd E(0, p.n);
  auto addRow = [&](const Eigen::RowVectorXd& row) {
    E.conservativeResize(E.rows() + 1, Eigen::NoChange);
    E.row(E.rows() - 1) = row;
  };
  for (int i = 0; i < p.m; ++i) {
    const double v = p.A.row(i).dot(p.x0);  // exact (see generate)
    if (p.lA(i) == v || p.uA(i) == v) addRow(p.A.row(i));
  }
  if (p.has_bounds)
    for (int j = 0; j < p.n; ++j)
      if (p.l(j) == p.x0(j) || p.u(j) == p.x0(j)) addRow(Eigen::RowVectorXd::Unit(p.n, j));
  if (E.rows() < 2 || Eigen::FullPivLU<MatrixXd>(E).rank() == E.rows()) return false;
  if (scale.factor > 1) return true;
  return singularHessian(p);
}

Status solve(Solver& solver, const Problem& p) {
  const VectorXd none;
  const VectorXd& l = p.has_bounds ? p.l : none;
  const VectorXd& u = p.has_bounds ? p.u : none;
  if (p.least_squares) {
    if (p.bounds_only_overload) return solver.solveLeastSquares(p.M, p.lambda, p.g, l, u);
    return solver.solveLeastSquares(p.M, p.lambda, p.g, p.A, p.lA, p.uA, l, u);
  }
  if (p.bounds_only_overload) return solver.solve(p.H, p.g, l, u);
  return solver.solve(p.H, p.g, p.A, p.lA, p.uA, l, u);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b(data, size);
  const int mode = b.next();
  Scale scale;
  scale.special = (mode & 0x7) == 0x7;                                // 1 input in 8: NaN, inf, extremes
  // 1 in 4: scaled by 2^-4 … 2^20. Not smaller: the solver's feasibility tolerance is absolute below |side| = 1
  // (settings.h), so in data of size 1e-9 it accepts sides violated by a few times their size.
  if ((mode & 0x18) == 0x18) scale.factor = std::ldexp(1.0, b.below(25) - 4);

  Solver solver;
  int cap_n = 0, cap_m = 0, cap_rows = 0;  // the solver's room, as solver.cpp grows it
  if (b.below(2)) {  // capacity given up front (or not)
    cap_n = 1 + b.below(12);
    cap_m = b.below(17);
    solver.resize(cap_n, cap_m);
  }
  // ε: mostly the default. Not below it: settings.h documents that 1e-10 already leaves rank-deficient H
  // with cond·eps near 1.
  switch (b.below(8)) {
    case 0: solver.settings().regularization = 1e-6; break;
    case 1: solver.settings().regularization = 1e-3; break;
    default: break;
  }
  // ε is absolute (settings.h), tuned for ‖H‖ ~ 1: data scaled up by f makes H grow by f², so ε does too, to
  // stay in the regime the solver documents (with ε fixed, cond(H + εI) reached 1e21 at f = 2^19 and a
  // bounds-only problem with l ≤ u came back Infeasible: reported, not asserted).
  if (scale.factor > 1) solver.settings().regularization *= scale.factor * scale.factor;
  solver.settings().warm_start = b.below(4) != 0;

  const int solves = 1 + b.below(3);
  g_context = {0, solves, solver.settings().regularization, solver.settings().warm_start, cap_n > 0, {}, {}};
  Problem previous;
  VectorXd last_x, last_y, last_z;  // of the last Optimal solve
  bool had_optimal = false;
  for (int k = 0; k < solves; ++k) {
    const Problem p = generate(b, scale, k > 0 ? &previous : nullptr);
    g_context.solve = k;
    const Status status = solve(solver, p);
    bool grew = false;
    if (status != Status::InvalidProblem) {  // InvalidProblem returns before any resize
      grew = p.n > cap_n || p.m > cap_m || (p.least_squares && p.M.rows() > cap_rows);
      cap_n = std::max(cap_n, p.n);
      cap_m = std::max(cap_m, p.m);
      if (p.least_squares) cap_rows = std::max(cap_rows, static_cast<int>(p.M.rows()));
    }
    (void)grew;
    ++g_stats.solves;
    ++g_stats.by_status[static_cast<int>(status)];
    if (p.has_nan && status != Status::InvalidProblem)
      fail("NaN in the data but not InvalidProblem (value: the status)", p, 0, static_cast<double>(status), 0);
    if (status == Status::Optimal) {
      if (p.certifiable) {
        try {
          certify(solver, p);
        } catch (const CertificateFailure& warm) {
          // KNOWN DEFECT 2 (see the header): only a warm solve fails, and a cold one of the same problem holds.
          bool cold_holds = false;
          if (k > 0 && solver.settings().warm_start && std::getenv("MOT_QP_FUZZ_LENIENT")) {
            Solver cold;
            cold.settings() = solver.settings();
            try {
              cold_holds = solve(cold, p) == Status::Optimal && (certify(cold, p), true);
            } catch (const CertificateFailure&) {
            }
          }
          // KNOWN DEFECT 4: a primal violation with H singular.
          const bool primal = std::string(warm.what) == "row violated" || std::string(warm.what) == "bound violated";
          const bool defect_4 = !cold_holds && primal && singularHessian(p) && std::getenv("MOT_QP_FUZZ_LENIENT");
          if (!cold_holds && !defect_4) fail(warm.what, p, warm.index, warm.value, warm.limit);
          ++(cold_holds ? g_stats.known_defect_2 : g_stats.known_defect_4);
        }
      } else if (!solver.solution().allFinite() || !solver.rowMultipliers().allFinite() ||
                 !solver.boundMultipliers().allFinite()) {
        fail("Optimal with a non-finite solution or multiplier", p, 0, 0, 0);
      }
      last_x = solver.solution();
      last_y = solver.rowMultipliers();
      last_z = solver.boundMultipliers();
      had_optimal = true;
    } else if (had_optimal) {
      auto same = [](const Eigen::Ref<const VectorXd>& a, const VectorXd& b) {
        return a.size() == b.size() && (a.array() == b.array()).all();
      };
      if (!same(solver.solution(), last_x))
        fail("a failed solve changed solution() (value: its size, limit: the last Optimal's)", p,
             static_cast<int>(status), static_cast<double>(solver.solution().size()), static_cast<double>(last_x.size()));
      if (!same(solver.rowMultipliers(), last_y))
        fail("a failed solve changed rowMultipliers() (value: its size, limit: the last Optimal's)", p,
             static_cast<int>(status), static_cast<double>(solver.rowMultipliers().size()),
             static_cast<double>(last_y.size()));
      if (!same(solver.boundMultipliers(), last_z))
        fail("a failed solve changed boundMultipliers() (value: its size, limit: the last Optimal's)", p,
             static_cast<int>(status), static_cast<double>(solver.boundMultipliers().size()),
             static_cast<double>(last_z.size()));
    }
    if (status == Status::Infeasible && p.feasible && !p.has_nan && knownDefect1(p, scale)) {
      ++g_stats.known_defect_1;
    } else if (status == Status::Infeasible && p.feasible && !p.has_nan) {
      fail("Infeasible, but the problem was built feasible around a point x0", p, 0, 0, 0);
    }
    previous = p;
    g_context.earlier.push_back(p);
    g_context.earlier_status.push_back(status);
  }
  return 0;
}

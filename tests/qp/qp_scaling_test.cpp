// Scaling extremes: an Optimal answer holds every side and the real problem's optimality conditions,
// whatever the size of g (up to 1e12) and of H (0, an LP, up to 1e12). Judged by the test-side checker
// (common/qp_reference.h), which shares no code with the engine; any other status is allowed to be
// honest, but the counts below pin how often the engine still certifies an answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "common/qp_reference.h"
#include "mot/qp/solver.h"
#include "mot/common/math.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;
using mot::testing::QpKind;
using mot::kInf;

// min gᵀx, g = −s·(2, 3), −1 ≤ x ≤ 1, x₀ + x₁ ≤ 1.5: the optimum is (0.5, 1) at every s. A side marked
// implied by the rows active at one step used to stay so after one of them left: "Optimal, x = (−1, 2.5)"
// from s = 2e4 (ε = 1e-12) or 1e8 (ε = 1e-9), x₁ 1.5 past its bound.
TEST(QpScaling, LinearProgramOfAnyGradientSizeKeepsItsBounds) {
  for (double regularization : {1e-9, 1e-12, 1e-6})
    for (double s = 1.0; s <= 1e12; s *= 10.0) {
      Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2, 2), A(1, 2);
      A << 1, 1;
      Eigen::VectorXd g(2), lA(1), uA(1), l = Eigen::VectorXd::Constant(2, -1), u = Eigen::VectorXd::Constant(2, 1);
      g << -2 * s, -3 * s;
      lA << -kInf;
      uA << 1.5;
      Solver solver;
      solver.settings().regularization = regularization;
      const Status status = solver.solve(H, g, A, lA, uA, l, u);
      ASSERT_EQ(status, Status::Optimal) << "s " << s << " ε " << regularization;
      EXPECT_NEAR(solver.solution()[0], 0.5, 1e-9) << "s " << s << " ε " << regularization;
      EXPECT_NEAR(solver.solution()[1], 1.0, 1e-9) << "s " << s << " ε " << regularization;
    }
}

// Random problems of every kind with g and H scaled apart by up to 24 orders of magnitude.
TEST(QpScaling, OptimalHoldsAtEveryScaleOfGAndH) {
  std::mt19937 rng(25);
  int optimal = 0, total = 0;
  double worst = 0.0;
  for (double h_scale : {0.0, 1e-6, 1.0, 1e6, 1e12})
    for (double g_scale : {1e-6, 1.0, 1e4, 1e8, 1e12})
      for (auto kind : mot::testing::kAllQpKinds) {
        const int n = 6 + static_cast<int>(rng() % 20);
        // H = 0 needs finite bounds on every variable to stay bounded: randomQp gives them to a
        // semi-definite H. A definite one may come without bounds: give it wide ones (its x₀ is N(0, 1)).
        auto qp = mot::testing::randomQp(rng, n, kind, /*strictly_pd=*/h_scale > 0.0 && rng() % 2 == 0);
        if (qp.l.size() != n) {
          qp.l = Eigen::VectorXd::Constant(n, -10.0);
          qp.u = Eigen::VectorXd::Constant(n, 10.0);
        }
        qp.H *= h_scale;
        qp.g *= g_scale;
        Solver solver;
        solver.settings().max_iterations = 20000;
        const Status status = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
        ++total;
        if (status != Status::Optimal) {
          std::printf("  H×%g g×%g kind %d n %d: %s\n", h_scale, g_scale, static_cast<int>(kind), n,
                      mot::qp::toString(status));
          EXPECT_NE(status, Status::Infeasible);  // feasible by construction
          EXPECT_NE(status, Status::Unbounded);   // every variable bounded where H is semi-definite
          continue;
        }
        ++optimal;
        const Eigen::VectorXd x = solver.solution(), y = solver.rowMultipliers(), z = solver.boundMultipliers();
        auto e = mot::testing::kktError(qp, 0.0, x, y, z);
        // kktError's complementarity is |multiplier|·distance: at g = 1e12 the multipliers are 1e12 and a
        // side met to rounding (1e-16) reads 1e-4. Judged in the gradient's scale, as stationarity is.
        const double scale = 1.0 + (qp.H * x).lpNorm<Eigen::Infinity>() + qp.g.lpNorm<Eigen::Infinity>() +
                             (qp.A.transpose() * y).lpNorm<Eigen::Infinity>() + z.lpNorm<Eigen::Infinity>();
        e.complementarity /= scale;
        worst = std::max(worst, e.worst());
        EXPECT_LT(e.primal, 1e-8) << "H×" << h_scale << " g×" << g_scale << " kind " << static_cast<int>(kind);
        EXPECT_LT(e.worst(), 1e-8) << "H×" << h_scale << " g×" << g_scale << " kind " << static_cast<int>(kind)
                                   << ": stationarity " << e.stationarity << " dual " << e.dual
                                   << " complementarity " << e.complementarity;
      }
  std::printf("scaling extremes: %d of %d Optimal, worst scaled KKT error %.3g\n", optimal, total, worst);
  EXPECT_EQ(optimal, total);  // every one certified since the shift grows with a large semi-definite H
}

// Linear programs (H = 0) of every kind up to n = 1,000: the answer sits at a vertex, often degenerate (fixed
// variables, rows active from one side at x₀), and the proximal passes alone keep the steps bounded.
TEST(QpScaling, LinearProgramsUpToAThousandVariablesAreCertified) {
  std::mt19937 rng(1000);
  int optimal = 0, total = 0;
  double worst = 0.0;
  struct Size {
    int n, rows;
  };
  for (const Size size : {Size{100, 0}, Size{300, 60}, Size{1000, 100}})
    for (auto kind : mot::testing::kAllQpKinds) {
      if (size.n > 100 && kind != QpKind::Degenerate && kind != QpKind::Mixed && kind != QpKind::BoundsOnly) continue;
      auto qp = mot::testing::randomQp(rng, size.n, kind, /*strictly_pd=*/false);
      if (size.rows > 0 && qp.m() > size.rows) {  // fewer rows at the larger sizes (a vertex in a bounded time)
        qp.A.conservativeResize(size.rows, Eigen::NoChange);
        qp.lA.conservativeResize(size.rows);
        qp.uA.conservativeResize(size.rows);
      }
      qp.H.setZero();
      Solver solver;
      solver.settings().max_iterations = 20000;
      const Status status = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
      ++total;
      if (status != Status::Optimal) {
        std::printf("  LP kind %d n %d m %d: %s\n", static_cast<int>(kind), qp.n(), qp.m(), mot::qp::toString(status));
        EXPECT_NE(status, Status::Infeasible);  // feasible by construction
        EXPECT_NE(status, Status::Unbounded);   // every variable bounded
        continue;
      }
      ++optimal;
      const Eigen::VectorXd x = solver.solution(), y = solver.rowMultipliers(), z = solver.boundMultipliers();
      const auto e = mot::testing::kktError(qp, 0.0, x, y, z);
      worst = std::max(worst, e.worst());
      EXPECT_LT(e.worst(), 1e-8) << "kind " << static_cast<int>(kind) << " n " << qp.n() << ": stationarity "
                                 << e.stationarity << " primal " << e.primal << " dual " << e.dual
                                 << " complementarity " << e.complementarity;
    }
  std::printf("linear programs: %d of %d Optimal, worst KKT error %.3g\n", optimal, total, worst);
  EXPECT_EQ(optimal, total);
}

}  // namespace

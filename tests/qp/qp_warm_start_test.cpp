// Warm start: same answer as a cold start, fewer iterations on a slowly changing sequence.
#include <gtest/gtest.h>

#include <random>

#include "common/qp_reference.h"
#include "mot/qp/solver.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;

TEST(QpWarmStart, SameSolutionFewerIterationsOnSlowlyChangingProblems) {
  std::mt19937 rng(21);
  std::normal_distribution<double> normal;
  for (int n : {10, 35, 60}) {
    for (auto kind : {mot::testing::QpKind::Inequality, mot::testing::QpKind::Mixed, mot::testing::QpKind::BoundsOnly}) {
      auto qp = mot::testing::randomQp(rng, n, kind, true);
      const Eigen::VectorXd dg = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
      Solver warm, cold;
      cold.settings().warm_start = false;
      long warm_iterations = 0, cold_iterations = 0;
      for (int step = 0; step < 50; ++step) {
        qp.g += 0.01 * dg;  // a smooth drift, like a controller's target between cycles
        if (qp.m() > 0) qp.lA.array() -= 0.001;
        ASSERT_EQ(warm.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);
        ASSERT_EQ(cold.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);
        EXPECT_LT((warm.solution() - cold.solution()).lpNorm<Eigen::Infinity>(), 1e-9) << "step " << step;
        if (step > 0) {  // the first solve of each solver is cold
          warm_iterations += warm.iterations();
          cold_iterations += cold.iterations();
        }
      }
      std::printf("n %d kind %d: warm %ld iterations, cold %ld\n", n, int(kind), warm_iterations, cold_iterations);
      EXPECT_LT(warm_iterations, cold_iterations / 2) << "n " << n;
    }
  }
}

TEST(QpWarmStart, WarmStartSurvivesAChangedActiveSet) {
  // A big jump in the data: the old active set is wrong, the answer must still be the cold one.
  std::mt19937 rng(22);
  auto qp = mot::testing::randomQp(rng, 30, mot::testing::QpKind::Mixed, true);
  Solver warm, cold;
  cold.settings().warm_start = false;
  ASSERT_EQ(warm.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);
  qp.g = -3.0 * qp.g;
  ASSERT_EQ(warm.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);
  ASSERT_EQ(cold.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);
  EXPECT_LT((warm.solution() - cold.solution()).lpNorm<Eigen::Infinity>(), 1e-9);
  const auto e = mot::testing::kktError(qp, warm.settings().regularization, warm.solution(), warm.rowMultipliers(),
                                        warm.boundMultipliers());
  EXPECT_LT(e.worst(), 1e-8);
}

}  // namespace

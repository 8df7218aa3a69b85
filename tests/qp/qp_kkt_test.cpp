// KKT conditions and agreement with ALGLIB's minqp on random problems of every kind.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <random>

#include "common/qp_reference.h"
#include "mot/qp/solver.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;
using mot::testing::DenseQp;
using mot::testing::QpKind;
constexpr auto& kKinds = mot::testing::kAllQpKinds;

Status solve(Solver& solver, const DenseQp& qp) {
  return solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
}

// The number of ALGLIB comparisons. ASan+UBSan (-O1) runs ALGLIB an order of magnitude slower, so the
// sanitizer build checks fewer problems (still ≥ 1000); MOT_QP_RANDOM_COUNT overrides both.
int randomCount() {
  if (const char* env = std::getenv("MOT_QP_RANDOM_COUNT")) return std::max(1, std::atoi(env));
#if defined(__SANITIZE_ADDRESS__)
  return 1000;
#else
  return 10000;
#endif
}

TEST(QpKkt, RandomProblemsSatisfyKkt) {
  std::mt19937 rng(7);
  Solver solver;
  solver.settings().warm_start = false;
  int solved = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 5 + static_cast<int>(rng() % 76);
    const QpKind kind = kKinds[trial % 7];
    const bool pd = (trial / 7) % 3 != 0;
    const DenseQp qp = mot::testing::randomQp(rng, n, kind, pd);
    const Status status = solve(solver, qp);
    ASSERT_EQ(status, Status::Optimal) << "trial " << trial << " n " << n << " kind " << int(kind);
    const auto e = mot::testing::kktError(qp, solver.settings().regularization, solver.solution(),
                                          solver.rowMultipliers(), solver.boundMultipliers());
    EXPECT_LT(e.stationarity, 1e-8) << "trial " << trial;
    EXPECT_LT(e.primal, 1e-8) << "trial " << trial;
    EXPECT_LT(e.dual, 1e-8) << "trial " << trial;
    EXPECT_LT(e.complementarity, 1e-8) << "trial " << trial;
    ++solved;
  }
  EXPECT_EQ(solved, 2000);
}

TEST(QpAlglib, AgreesWithAlglibOnRandomProblems) {
  const int count = randomCount();
  std::mt19937 rng(11);
  Solver solver;
  int compared = 0, compared_x = 0, alglib_failed = 0;
  double worst_obj = 0, worst_x = 0;
  for (int trial = 0; trial < count; ++trial) {
    // Mostly small and medium sizes keep ALGLIB's share of the run time bounded.
    const int n = trial % 10 == 0 ? 40 + static_cast<int>(rng() % 41) : 5 + static_cast<int>(rng() % 30);
    const QpKind kind = kKinds[trial % 7];
    const bool pd = (trial / 7) % 4 != 0;
    const DenseQp qp = mot::testing::randomQp(rng, n, kind, pd);
    solver.resetWarmStart();
    ASSERT_EQ(solve(solver, qp), Status::Optimal) << "trial " << trial;
    Eigen::VectorXd xr;
    double fr = 0;
    if (!mot::testing::alglibSolve(qp, xr, &fr)) {
      ++alglib_failed;
      continue;
    }
    // ALGLIB's answer may be slightly infeasible; compare objectives relative to their size.
    const double f = mot::testing::qpObjective(qp, Eigen::VectorXd(solver.solution()));
    const double rel = std::abs(f - fr) / std::max(1.0, std::abs(fr));
    worst_obj = std::max(worst_obj, rel);
    EXPECT_LT(rel, 1e-6) << "trial " << trial << " n " << n << " kind " << int(kind) << " f " << f << " ref " << fr;
    ++compared;
    if (pd) {
      const double dx = (Eigen::VectorXd(solver.solution()) - xr).lpNorm<Eigen::Infinity>() /
                        std::max(1.0, xr.lpNorm<Eigen::Infinity>());
      worst_x = std::max(worst_x, dx);
      EXPECT_LT(dx, 1e-5) << "trial " << trial << " n " << n << " kind " << int(kind);
      ++compared_x;
    }
  }
  RecordProperty("compared", compared);
  std::printf("compared %d objectives (%d solutions), ALGLIB failed %d; worst rel objective %.3g, worst x %.3g\n",
              compared, compared_x, alglib_failed, worst_obj, worst_x);
  EXPECT_GE(compared, count * 99 / 100);
}

}  // namespace

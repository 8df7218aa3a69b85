// The hard QP suite (tests/common/qp_suite.h) judged as qpbenchmark judges: at each accuracy (1e-9, 1e-6,
// 1e-3; the engine told the same through Settings::absolute_tolerances), an Optimal answer must pass the
// independent judge (no status lies), a feasible bounded problem must never be called Infeasible or
// Unbounded, and an infeasible one never Optimal. Success rates are pinned from below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>

#include "common/qp_suite.h"
#include "mot/qp/solver.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;

struct Tally {
  int problems = 0, success = 0, lies = 0, false_infeasible = 0, other = 0;
};

TEST(QpHard, StatusesAreTrueAtEveryAccuracy) {
#if defined(__SANITIZE_ADDRESS__)
  const int count = 8;
#else
  const int count = 40;
#endif
  const auto suite = mot::testing::hardQpSuite(2026, count, 120);
  // Success pinned from below per accuracy (measured: 83.8 %, 95.0 %, 100 % of 240). What fails at 1e-9 is
  // large-norm problems (‖x‖ 1e3–1e5), whose duality gap cannot be certified in double precision: the
  // dual residual's rounding, times x, is above 1e-9. They are reported NumericalFailure, not Optimal.
  const std::map<double, double> pinned = {{1e-9, 0.8}, {1e-6, 0.93}, {1e-3, 0.99}};
  for (double accuracy : {1e-9, 1e-6, 1e-3}) {
    std::map<std::string, Tally> tally;
    Tally all;
    int certified = 0;
    double least_norm = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < suite.size(); ++k) {
      const auto& p = suite[k];
      Solver solver;
      solver.settings().warm_start = false;
      solver.settings().absolute_tolerances = true;
      solver.settings().feasibility_tolerance = accuracy;
      solver.settings().optimality_tolerance = accuracy;
      solver.settings().max_iterations = 10000;
      const Status status = solver.solve(p.qp.H, p.qp.g, p.qp.A, p.qp.lA, p.qp.uA, p.qp.l, p.qp.u);
      Tally& t = tally[p.family];
      ++t.problems;
      if (!p.feasible) {
        EXPECT_NE(status, Status::Optimal) << p.family << " #" << k;
        if (status == Status::Optimal) ++t.lies;
        else if (status == Status::Infeasible) ++t.success;
        else ++t.other;
        if (status == Status::Infeasible && solver.hasInfeasibilityCertificate()) {
          ++certified;
          const auto f = mot::testing::farkasCheck(p.qp, solver.infeasibilityRows(), solver.infeasibilityBounds());
          least_norm = std::min(least_norm, f.least_norm);
          EXPECT_TRUE(f.proves(1e8)) << p.family << " #" << k << ": support " << f.support << " ‖Aᵀy + z‖ " << f.residual;
        }
        continue;
      }
      if (status == Status::Optimal) {
        const auto r = mot::testing::judge(p.qp, solver.solution(), solver.rowMultipliers(), solver.boundMultipliers());
        EXPECT_TRUE(r.within(accuracy)) << p.family << " #" << k << " at " << accuracy << ": primal " << r.primal
                                        << " dual " << r.dual << " gap " << r.gap;
        if (r.within(accuracy)) ++t.success;
        else ++t.lies;
      } else if (status == Status::Infeasible || status == Status::Unbounded) {
        ADD_FAILURE() << p.family << " #" << k << " is feasible and bounded, reported " << mot::qp::toString(status)
                      << " at " << accuracy;
        ++t.false_infeasible;
      } else {
        EXPECT_EQ(status, Status::NumericalFailure) << p.family << " #" << k;  // uncertified: not an iteration cap
        ++t.other;
      }
    }
    for (const auto& [family, t] : tally) {
      std::printf("accuracy %.0e  %-13s %3d problems: %3d solved, %d lies, %d false infeasible, %d not solved\n", accuracy,
                  family.c_str(), t.problems, t.success, t.lies, t.false_infeasible, t.other);
      all.problems += t.problems;
      all.success += t.success;
      all.other += t.other;
    }
    std::printf("accuracy %.0e  %d Infeasible answers proved by their certificate: no x of ‖x‖₁ < %.3g is feasible\n",
                accuracy, certified, least_norm);
    const double rate = static_cast<double>(all.success) / all.problems;
    std::printf("accuracy %.0e  all %d: %.1f %% solved (statuses true)\n", accuracy, all.problems, 100.0 * rate);
    EXPECT_GE(rate, pinned.at(accuracy)) << "at " << accuracy;
  }
}

}  // namespace

// The default (scaled) tolerances on the same suite: an Optimal answer meets the real problem's KKT
// conditions, judged by the test-side checker with ε = 0 (not the engine's ε-problem).
TEST(QpHard, DefaultStatusesAreTrue) {
#if defined(__SANITIZE_ADDRESS__)
  const int count = 8;
#else
  const int count = 40;
#endif
  const auto suite = mot::testing::hardQpSuite(7, count, 120);
  int optimal = 0, feasible = 0;
  double worst = 0;
  for (std::size_t k = 0; k < suite.size(); ++k) {
    const auto& p = suite[k];
    Solver solver;
    solver.settings().max_iterations = 10000;
    const Status status = solver.solve(p.qp.H, p.qp.g, p.qp.A, p.qp.lA, p.qp.uA, p.qp.l, p.qp.u);
    if (!p.feasible) {
      EXPECT_EQ(status, Status::Infeasible) << p.family << " #" << k;
      continue;
    }
    ++feasible;
    EXPECT_NE(status, Status::Infeasible) << p.family << " #" << k;
    EXPECT_NE(status, Status::Unbounded) << p.family << " #" << k;
    if (status != Status::Optimal) continue;
    ++optimal;
    const auto e = mot::testing::kktError(p.qp, 0.0, solver.solution(), solver.rowMultipliers(), solver.boundMultipliers());
    worst = std::max(worst, e.worst());
    EXPECT_LT(e.worst(), 1e-8) << p.family << " #" << k << ": stationarity " << e.stationarity << " primal " << e.primal
                               << " dual " << e.dual << " complementarity " << e.complementarity;
  }
  std::printf("default tolerances: %d of %d feasible problems Optimal, worst scaled KKT error %.3g\n", optimal, feasible, worst);
  EXPECT_GE(optimal, feasible * 95 / 100);
}

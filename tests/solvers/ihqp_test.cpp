// iHQP: the published small cases, and random hierarchies against ALGLIB solved level by level.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <limits>
#include <random>

#include "common/hierarchy_reference.h"
#include "common/qp_reference.h"
#include "mot/solvers/ihqp.h"
#include "mot/common/math.h"

namespace {
using mot::solvers::Ihqp;
using mot::solvers::Problem;
using mot::solvers::Status;
using mot::testing::referenceHierarchy;
using mot::testing::taskValue;
using mot::kInf;

Problem threeVariables(std::initializer_list<int> level_rows) {
  Problem p;
  p.n = 3;
  for (int r : level_rows) {
    p.levels.emplace_back();
    p.levels.back().resize(r, 3);
  }
  p.global.resize(0, 3);
  p.lower_bound = Eigen::VectorXd::Constant(3, -10.0);
  p.upper_bound = Eigen::VectorXd::Constant(3, 10.0);
  return p;
}

TEST(IhqpPublished, OneRowWithBounds) {
  Problem p = threeVariables({1});
  p.levels[0].A << 1, 1, 1;
  p.levels[0].b << 10;
  Ihqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  EXPECT_LT((x - Eigen::Vector3d::Constant(10.0 / 3.0)).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(IhqpPublished, HigherPriorityRowAndBounds) {
  // Level 1: x1 + x3 = 20, which with |x| ≤ 10 forces x1 = x3 = 10; level 2: x1 + x2 + x3 = 10.
  Problem p = threeVariables({1, 1});
  p.levels[0].A << 1, 0, 1;
  p.levels[0].b << 20;
  p.levels[1].A << 1, 1, 1;
  p.levels[1].b << 10;
  Ihqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  EXPECT_LT((x - Eigen::Vector3d(10, -10, 10)).lpNorm<Eigen::Infinity>(), 1e-6) << x.transpose();
}

TEST(IhqpPublished, TwoStackedRowsGiveTheMinimumNormSolution) {
  Problem p = threeVariables({2});
  p.levels[0].A << 1, 1, 1, 0, 1, 1;
  p.levels[0].b << 6, 5;
  Ihqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  EXPECT_LT((x - Eigen::Vector3d(1, 2.5, 2.5)).lpNorm<Eigen::Infinity>(), 1e-6) << x.transpose();
}

TEST(IhqpStatus, InfeasibleKeepsTheLastSolution) {
  Problem p = threeVariables({1});
  p.levels[0].A << 1, 1, 1;
  p.levels[0].b << 10;
  Ihqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  const Eigen::VectorXd good = x;
  p.lower_bound[1] = 11;  // l > u
  EXPECT_EQ(solver.solve(p, x), Status::Infeasible);
  EXPECT_EQ(x, good);
  EXPECT_EQ(solver.solution(), good);
  p.lower_bound[1] = -10;
  p.global.resize(2, 3);  // contradictory equalities; shape changed on purpose: InvalidProblem first
  EXPECT_EQ(solver.solve(p, x), Status::InvalidProblem);
  solver.init(p);
  p.global.C << 1, 0, 0, 1, 0, 0;
  p.global.lower << 1, 2;
  p.global.upper << 1, 2;
  EXPECT_EQ(solver.solve(p, x), Status::Infeasible);
  EXPECT_EQ(x, good);
}

TEST(IhqpRankDeficiency, DependentInconsistentRowsAboveDoNotMakeLowerLevelsInfeasible) {
  // Level 1 repeats one direction three times with contradictory targets (rank 1, residual > 0) and
  // its optimum sits on a bound; stacking A₁x = A₁x₁* as rows would give three dependent equalities.
  Problem p = threeVariables({3, 1});
  p.levels[0].A << 1, 1, 0, 1, 1, 0, 2, 2, 0;
  p.levels[0].b << 1, 3, 100;
  p.levels[1].A << 0, 0, 1;
  p.levels[1].b << 5;
  Ihqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  // Level 1 alone: x1 + x2 = t minimises (t−1)² + (t−3)² + (2t−100)², t = 208/6, beyond the bounds:
  // t = 20 at x1 = x2 = 10.
  EXPECT_NEAR(x[0] + x[1], 20.0, 1e-6);
  EXPECT_NEAR(x[2], 5.0, 1e-6);
  EXPECT_EQ(solver.freedom()[0], 2);  // one direction frozen, not three
}

TEST(IhqpWarmStart, SameSolutionAsColdAndFewerIterations) {
  std::mt19937 rng(12);
  std::normal_distribution<double> normal;
  Problem p;
  p.n = 20;
  for (int rows : {6, 3, 15}) {
    p.levels.emplace_back();
    p.levels.back().resize(rows, 20);
    p.levels.back().A = Eigen::MatrixXd::NullaryExpr(rows, 20, [&] { return normal(rng); });
    p.levels.back().b = Eigen::VectorXd::NullaryExpr(rows, [&] { return 3.0 * normal(rng); });
  }
  p.global.resize(0, 20);
  p.lower_bound = Eigen::VectorXd::Constant(20, -0.5);
  p.upper_bound = Eigen::VectorXd::Constant(20, 0.5);
  mot::solvers::IhqpOptions cold_options;
  cold_options.qp.warm_start = false;
  Ihqp warm(p), cold(p, cold_options);
  long warm_iterations = 0, cold_iterations = 0;
  for (int cycle = 0; cycle < 40; ++cycle) {
    p.levels[0].b.array() += 0.01;
    Eigen::VectorXd xw, xc;
    ASSERT_EQ(warm.solve(p, xw), Status::Optimal);
    ASSERT_EQ(cold.solve(p, xc), Status::Optimal);
    EXPECT_LT((xw - xc).lpNorm<Eigen::Infinity>(), 1e-8) << "cycle " << cycle;
    if (cycle > 0) {
      warm_iterations += warm.iterations();
      cold_iterations += cold.iterations();
    }
  }
  std::printf("iHQP: warm %ld iterations, cold %ld\n", warm_iterations, cold_iterations);
  EXPECT_LT(warm_iterations, cold_iterations / 2);
}

// ---- random hierarchies against ALGLIB, level by level ----

struct RandomHierarchy {
  Problem problem;
};

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

Problem randomHierarchy(std::mt19937& rng, int n, int levels, bool with_inequalities) {
  std::uniform_real_distribution<double> uni(0, 1);
  Problem p;
  p.n = n;
  const Eigen::VectorXd x0 = gaussian(rng, n, 1) * 0.5;
  for (int i = 0; i < levels; ++i) {
    mot::solvers::Level L;
    const int r = 1 + static_cast<int>(uni(rng) * n * 0.6);
    // Local constraints mostly on the first level: below, they often contradict the optima above
    // (those cases are checked too, as confirmed infeasibility).
    const double local_probability = i == 0 ? 0.6 : 0.15;
    L.resize(r, n, with_inequalities && uni(rng) < local_probability ? 1 + static_cast<int>(uni(rng) * 4) : 0);
    if (uni(rng) < 0.3) {  // rank-deficient task
      const int rank = std::max(1, r / 2);
      L.A = gaussian(rng, r, rank) * gaussian(rng, rank, n);
    } else {
      L.A = gaussian(rng, r, n);
    }
    if (i > 0 && uni(rng) < 0.3) L.A.row(0) = p.levels[0].A.row(0);  // repeats a higher row
    L.b = gaussian(rng, r, 1) * 2.0;
    if (uni(rng) < 0.3) {
      const Eigen::MatrixXd S = gaussian(rng, r, r);
      L.W = S * S.transpose() / r + 0.1 * Eigen::MatrixXd::Identity(r, r);
    } else if (uni(rng) < 0.3) {  // diagonal (the solvers' row-scaling path), some rows weighted 0
      L.W.setZero();
      for (int t = 0; t < r; ++t) L.W(t, t) = uni(rng) < 0.15 ? 0.0 : 0.05 + 2.0 * uni(rng);
    }
    if (L.constraints.rows() > 0) {
      L.constraints.C = gaussian(rng, L.constraints.rows(), n);
      const Eigen::VectorXd cx = L.constraints.C * x0;
      for (int t = 0; t < L.constraints.rows(); ++t) {
        L.constraints.lower[t] = cx[t] - uni(rng) * 0.5;
        L.constraints.upper[t] = i == 0 && uni(rng) < 0.2 ? L.constraints.lower[t] : cx[t] + uni(rng) * 0.5;
      }
    }
    p.levels.push_back(L);
  }
  const int global = with_inequalities ? static_cast<int>(uni(rng) * 5) : 0;
  p.global.resize(global, n);
  if (global > 0) {
    p.global.C = gaussian(rng, global, n);
    const Eigen::VectorXd cx = p.global.C * x0;
    for (int t = 0; t < global; ++t) {
      p.global.lower[t] = uni(rng) < 0.5 ? cx[t] - uni(rng) * 0.5 : -kInf;
      p.global.upper[t] = cx[t] + uni(rng) * 0.5;
    }
  }
  if (with_inequalities) {
    p.lower_bound = x0.array() - 0.3 - Eigen::ArrayXd::NullaryExpr(n, [&] { return uni(rng); });
    p.upper_bound = x0.array() + 0.3 + Eigen::ArrayXd::NullaryExpr(n, [&] { return uni(rng); });
  }
  return p;
}

// exact: the reference levels are solved through their KKT systems (equality-only problems) instead
// of ALGLIB, and the tolerance tightens from 1e-5 to 1e-9.
void compareWithReference(bool with_inequalities, int trials, unsigned seed, bool exact = false) {
  const double tolerance = exact ? 1e-9 : 1e-5;
  std::mt19937 rng(seed);
  int compared = 0, infeasible = 0;
  double worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 5 + static_cast<int>(rng() % 26);
    const int levels = 2 + static_cast<int>(rng() % 4);
    const Problem p = randomHierarchy(rng, n, levels, with_inequalities);
    mot::solvers::IhqpOptions options;
    options.regularization = 1e-6;  // ALGLIB's IPM is only accurate on reasonably conditioned levels
    Ihqp solver(p, options);
    Eigen::VectorXd x;
    const Status status = solver.solve(p, x);
    std::vector<Eigen::VectorXd> reference;
    std::vector<double> violations;
    const int ref_failed = referenceHierarchy(p, options.regularization, reference, &violations, exact);
    if (status == Status::Infeasible) {
      // A lower level's local constraints can be incompatible with the optima above: then the
      // reference must fail at the same level — or return a point violating that level's constraints
      // by more than 1e-7, since ALGLIB's IPM answers an empty set with a slightly infeasible point.
      const bool reference_agrees = ref_failed == solver.failedLevel() ||
                                    ((ref_failed < 0 || ref_failed > solver.failedLevel()) &&
                                     violations[solver.failedLevel()] > 1e-7);
      EXPECT_TRUE(reference_agrees) << "trial " << trial << " n " << n << " levels " << levels << " ref failed at "
                                    << ref_failed << ", iHQP at " << solver.failedLevel() << " violation "
                                    << (ref_failed < 0 || ref_failed > solver.failedLevel() ? violations[solver.failedLevel()] : -1.0);
      ++infeasible;
      continue;
    }
    ASSERT_EQ(status, Status::Optimal) << "trial " << trial;
    if (ref_failed >= 0) continue;
    ++compared;
    for (int i = 0; i < levels; ++i) {
      // Level i's task at iHQP's answer equals the reference optimum of level i.
      const double mine = taskValue(p.levels[i], x);
      const double ref = taskValue(p.levels[i], reference[i]);
      // Scaled by the value's sensitivity to x: ‖A‖²‖x‖² (ALGLIB is accurate in x, not in the value).
      const double scale = std::max({1.0, std::abs(ref), p.levels[i].A.squaredNorm() * reference[i].squaredNorm() * 1e-3});
      const double err = std::abs(mine - ref) / scale;
      worst = std::max(worst, err);
      EXPECT_LT(err, tolerance) << "trial " << trial << " level " << i << " of " << levels << " n " << n << ": " << mine
                           << " vs " << ref;
    }
  }
  std::printf("compared %d hierarchies (%d infeasible, confirmed by the reference), worst relative level residual difference %.3g\n",
              compared, infeasible, worst);
  EXPECT_GE(compared, trials / 2);
}

TEST(IhqpHierarchy, EqualityOnlyLevelsMatchAlglibLevelByLevel) { compareWithReference(false, 150, 1); }
TEST(IhqpHierarchy, ConstrainedLevelsMatchAlglibLevelByLevel) { compareWithReference(true, 300, 2); }
TEST(IhqpHierarchy, EqualityOnlyLevelsMatchExactKktLevelByLevel) { compareWithReference(false, 300, 3, true); }

}  // namespace

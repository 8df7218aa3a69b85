// Ihqp::levelMultipliers: the multipliers of each level's QP on the problem's own rows and bounds, checked
// by this test's own KKT conditions (not the solver's): stationarity in the null space of the levels above,
// the sign convention, and complementarity.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "mot/solvers/ihqp.h"
#include "mot/common/math.h"

namespace {

using mot::solvers::Ihqp;
using mot::solvers::Problem;
using mot::solvers::Status;

using mot::kInf;

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

// An orthonormal basis of null(A).
Eigen::MatrixXd nullSpace(const Eigen::MatrixXd& A) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()[i] > 1e-10;
  return svd.matrixV().rightCols(A.cols() - rank);
}

// Sign and complementarity of multipliers y on rows lo ≤ C x ≤ hi: y > 0 only at the upper side, < 0 only at the lower.
void expectComplementary(const Eigen::VectorXd& y, const Eigen::VectorXd& Cx, const Eigen::VectorXd& lo,
                         const Eigen::VectorXd& hi, const char* what) {
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (y[i] > 1e-9) {
      EXPECT_NEAR(Cx[i], hi[i], 1e-7) << what << " " << i << ": y > 0 off its upper side";
    }
    if (y[i] < -1e-9) {
      EXPECT_NEAR(Cx[i], lo[i], 1e-7) << what << " " << i << ": y < 0 off its lower side";
    }
  }
}

TEST(IhqpMultipliers, TheLastLevelIsStationaryInTheNullSpaceOfTheLevelsAbove) {
  std::mt19937 rng(7);
  int checked_active = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 8;
    Problem p;
    p.n = n;
    p.levels.resize(2);
    p.levels[0].resize(2, n);
    p.levels[0].A = gaussian(rng, 2, n);
    p.levels[0].b = gaussian(rng, 2, 1);
    p.levels[1].resize(n, n);
    p.levels[1].A.setIdentity();
    p.levels[1].b = 3.0 * gaussian(rng, n, 1);  // far outside the bounds: many become active
    p.levels[0].constraints.resize(1, n);  // a local row of level 0 (so of every level below it too)
    p.levels[0].constraints.C = gaussian(rng, 1, n);
    p.levels[0].constraints.upper.setConstant(1, 0.3);
    p.global.resize(1, n);
    p.global.C = gaussian(rng, 1, n);
    p.global.lower.setConstant(1, -0.5);
    p.global.upper.setConstant(1, 0.5);
    p.lower_bound.setConstant(n, -0.4);
    p.upper_bound.setConstant(n, 0.4);
    Ihqp solver(p);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.solve(p, x), Status::Optimal);
    ASSERT_TRUE(solver.levelSolved(0) && solver.levelSolved(1));
    EXPECT_EQ(solver.levelMultiplierRows(0), 2);
    ASSERT_EQ(solver.levelMultiplierRows(1), 2);
    Eigen::VectorXd y(2), z(n);
    ASSERT_TRUE(solver.levelMultipliers(1, y, z));
    // C: the global row, then level 0's local row (level 1 has none).
    Eigen::MatrixXd C(2, n);
    C << p.global.C, p.levels[0].constraints.C;
    const double lambda = solver.options().regularization;
    const Eigen::VectorXd gradient = p.levels[1].A.transpose() * (p.levels[1].A * x - p.levels[1].b) + lambda * x;
    const Eigen::MatrixXd N = nullSpace(p.levels[0].A);
    const Eigen::VectorXd residual = N.transpose() * (gradient + C.transpose() * y + z);
    EXPECT_LT(residual.norm(), 1e-7 * (1 + gradient.norm())) << "trial " << trial;
    Eigen::Vector2d lo(-0.5, -kInf), hi(0.5, 0.3);
    expectComplementary(y, C * x, lo, hi, "row");
    expectComplementary(z, x, p.lower_bound, p.upper_bound, "bound");
    checked_active += (z.array().abs() > 1e-6).count() + (y.array().abs() > 1e-6).count();
  }
  EXPECT_GT(checked_active, 50);  // the test saw active sets, not only zeros
}

TEST(IhqpMultipliers, OneLevelIsFullyStationaryWithBoundsAsBounds) {
  std::mt19937 rng(3);
  const int n = 6;
  Problem p;
  p.n = n;
  p.levels.resize(1);
  p.levels[0].resize(4, n);
  p.levels[0].A = gaussian(rng, 4, n);
  p.levels[0].b = 5.0 * gaussian(rng, 4, 1);
  p.global.resize(0, n);
  p.lower_bound.setConstant(n, -0.2);
  p.upper_bound.setConstant(n, 0.2);
  Ihqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  Eigen::VectorXd y(0), z(n);
  ASSERT_TRUE(solver.levelMultipliers(0, y, z));
  const Eigen::VectorXd gradient =
      p.levels[0].A.transpose() * (p.levels[0].A * x - p.levels[0].b) + solver.options().regularization * x;
  EXPECT_LT((gradient + z).norm(), 1e-7 * (1 + gradient.norm()));
  expectComplementary(z, x, p.lower_bound, p.upper_bound, "bound");
  EXPECT_GT((z.array().abs() > 1e-6).count(), 0);
}

TEST(IhqpMultipliers, UnsolvedLevelsAndWrongSizesSayNo) {
  const int n = 2;
  Problem p;
  p.n = n;
  p.levels.resize(2);
  p.levels[0].resize(1, n);
  p.levels[0].A << 1, 0;
  p.levels[0].b << 1;
  p.levels[0].constraints.resize(1, n);  // x0 ≥ 2 and x0 ≤ 1.5 (global): infeasible at level 0
  p.levels[0].constraints.C << 1, 0;
  p.levels[0].constraints.lower << 2;
  p.levels[1].resize(1, n);
  p.levels[1].A << 0, 1;
  p.levels[1].b << 1;
  p.global.resize(1, n);
  p.global.C << 1, 0;
  p.global.upper << 1.5;
  Ihqp solver(p);
  Eigen::VectorXd x;
  EXPECT_EQ(solver.solve(p, x), Status::Infeasible);
  EXPECT_FALSE(solver.levelSolved(0));
  Eigen::VectorXd y(2), z(n);
  EXPECT_FALSE(solver.levelMultipliers(0, y, z));
  EXPECT_FALSE(solver.levelMultipliers(1, y, z));
  EXPECT_FALSE(solver.levelMultipliers(5, y, z));
  p.levels[0].constraints.lower << 0;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  Eigen::VectorXd wrong(3);
  EXPECT_FALSE(solver.levelMultipliers(0, wrong, z));
  EXPECT_TRUE(solver.levelMultipliers(0, y, z));
}

}  // namespace

// eHQP: published cases, an independent reference from Eigen's CompleteOrthogonalDecomposition, strict
// priority, equality constraints as a top level, damping.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>
#include <string>

#include "mot/solvers/ehqp.h"

namespace {
using mot::solvers::Ehqp;
using mot::solvers::Level;
using mot::solvers::Problem;
using mot::solvers::Status;

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

Problem levels(int n, const std::vector<int>& rows) {
  Problem p;
  p.n = n;
  for (int r : rows) {
    p.levels.emplace_back();
    p.levels.back().resize(r, n);
  }
  p.global.resize(0, n);
  return p;
}

TEST(EhqpPublished, TwoStackedRowsGiveTheMinimumNormSolution) {
  Problem p = levels(3, {2});
  p.levels[0].A << 1, 1, 1, 0, 1, 1;
  p.levels[0].b << 6, 5;
  Ehqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  EXPECT_LT((x - Eigen::Vector3d(1, 2.5, 2.5)).norm(), 1e-12);
}

TEST(EhqpPublished, OneRowIgnoresBounds) {
  Problem p = levels(3, {1});
  p.levels[0].A << 1, 1, 1;
  p.levels[0].b << 10;
  p.lower_bound = Eigen::VectorXd::Constant(3, -1.0);  // ignored by eHQP
  p.upper_bound = Eigen::VectorXd::Constant(3, 1.0);
  Ehqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  EXPECT_LT((x - Eigen::Vector3d::Constant(10.0 / 3.0)).norm(), 1e-12);
}

// The recursion of eq. (8), with pseudo-inverses from Eigen's COD and Ã = LᵀA for W = LLᵀ (another
// square root than the solver's; the result does not depend on the choice).
Eigen::VectorXd reference(const Problem& p) {
  const int n = p.n;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  for (const Level& L : p.levels) {
    const Eigen::MatrixXd F = Eigen::LLT<Eigen::MatrixXd>(L.W).matrixU();
    const Eigen::MatrixXd A = F * L.A;
    const Eigen::VectorXd b = F * L.b;
    // Truncated pseudo-inverse: directions below 1e-9 of the level's own scale are singular.
    const Eigen::MatrixXd AP = A * P;
    const double threshold = 1e-9 * A.norm();
    const double max_pivot = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(AP).maxPivot();
    Eigen::MatrixXd pinv = Eigen::MatrixXd::Zero(n, A.rows());
    if (max_pivot > threshold) {
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
      cod.setThreshold(threshold / max_pivot);
      cod.compute(AP);
      pinv = cod.pseudoInverse();
    }
    x += pinv * (b - A * x);
    P -= pinv * (A * P);
    // Snap P back to an orthogonal projector (eigenvalues 0 or 1): the plain update accumulates
    // rounding that a later near-singular level would amplify into a spurious direction.
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (P + P.transpose()));
    Eigen::MatrixXd V(n, 0);
    for (int k = 0; k < n; ++k)
      if (es.eigenvalues()[k] > 0.5) {
        V.conservativeResize(n, V.cols() + 1);
        V.rightCols(1) = es.eigenvectors().col(k);
      }
    P = V * V.transpose();
  }
  return x;
}

Problem randomEqualityHierarchy(std::mt19937& rng, int n, int count) {
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<int> rows;
  for (int i = 0; i < count; ++i) rows.push_back(1 + static_cast<int>(uni(rng) * n * 0.6));
  Problem p = levels(n, rows);
  for (int i = 0; i < count; ++i) {
    Level& L = p.levels[i];
    const int r = rows[i];
    if (uni(rng) < 0.3) {
      const int rank = std::max(1, r / 2);
      L.A = gaussian(rng, r, rank) * gaussian(rng, rank, n);
    } else {
      L.A = gaussian(rng, r, n);
    }
    if (i > 0 && uni(rng) < 0.3) L.A.row(0) = p.levels[0].A.row(0);
    L.b = gaussian(rng, r, 1);
    if (uni(rng) < 0.4) {
      const Eigen::MatrixXd S = gaussian(rng, r, r);
      L.W = S * S.transpose() / r + 0.1 * Eigen::MatrixXd::Identity(r, r);
    } else if (uni(rng) < 0.3) {  // diagonal (the solvers' row-scaling path), some rows weighted 0
      L.W.setZero();
      for (int t = 0; t < r; ++t) L.W(t, t) = 0.05 + 2.0 * uni(rng);
    }
  }
  return p;
}

TEST(EhqpReference, MatchesTheProjectorRecursionWithCod) {
  std::mt19937 rng(4);
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 3 + static_cast<int>(rng() % 40);
    const Problem p = randomEqualityHierarchy(rng, n, 2 + static_cast<int>(rng() % 4));
    Ehqp solver(p);
    Eigen::VectorXd x;
    ASSERT_EQ(solver.solve(p, x), Status::Optimal);
    const Eigen::VectorXd expected = reference(p);
    const double err = (x - expected).norm() / std::max(1.0, expected.norm());
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-9) << "trial " << trial << " n " << n << " x " << x.norm() << " ref " << expected.norm();
  }
  std::printf("worst relative difference from the COD recursion: %.3g\n", worst);
}

TEST(EhqpPriority, AddingAConflictingLowerLevelLeavesTheHigherOneUnchanged) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + static_cast<int>(rng() % 30);
    Problem high = randomEqualityHierarchy(rng, n, 2);
    Problem both = high;
    Level conflicting;
    conflicting.resize(n, n);  // wants every variable somewhere else: conflicts with everything above
    conflicting.A = gaussian(rng, n, n);
    conflicting.b = gaussian(rng, n, 1) * 10.0;
    both.levels.push_back(conflicting);
    Ehqp a(high), b(both);
    Eigen::VectorXd xa, xb;
    ASSERT_EQ(a.solve(high, xa), Status::Optimal);
    ASSERT_EQ(b.solve(both, xb), Status::Optimal);
    for (int i = 0; i < 2; ++i) {
      const Level& L = high.levels[i];
      const double ra = (L.A * xa - L.b).norm(), rb = (L.A * xb - L.b).norm();
      EXPECT_NEAR(ra, rb, 1e-9 * std::max(1.0, ra)) << "trial " << trial << " level " << i;
      EXPECT_LT((L.A * (xa - xb)).norm(), 1e-9 * std::max(1.0, (L.A * xa).norm())) << "trial " << trial;
    }
    // And the lower level did move x (it had freedom left whenever n exceeds the rows above).
    const int above = high.levels[0].rows() + high.levels[1].rows();
    if (above < n) {
      EXPECT_GT((xa - xb).norm(), 1e-6);
    }
  }
}

TEST(EhqpConstraints, EqualityRowsActAsTheTopLevel) {
  Problem p = levels(3, {1});
  p.levels[0].A << 1, 1, 1;
  p.levels[0].b << 10;
  p.global.resize(2, 3);
  p.global.C << 1, 0, 1, 0, 1, 0;
  p.global.lower << 20, -100;  // row 0 an equality (x1 + x3 = 20), row 1 an inequality: ignored
  p.global.upper << 20, 100;
  Ehqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  EXPECT_NEAR(x[0] + x[2], 20.0, 1e-12);
  EXPECT_NEAR(x[0], x[2], 1e-12);   // minimum norm inside the equality
  EXPECT_NEAR(x[1], -10.0, 1e-12);  // the task takes what is left: x1 + x2 + x3 = 10
}

TEST(EhqpDamping, DampedStepIsTheTikhonovSolution) {
  std::mt19937 rng(6);
  Problem p = levels(6, {4});
  p.levels[0].A = gaussian(rng, 4, 6);
  p.levels[0].b = gaussian(rng, 4, 1);
  mot::solvers::EhqpOptions options;
  options.damping = 0.3;
  Ehqp solver(p, options);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  const Eigen::MatrixXd& A = p.levels[0].A;
  const Eigen::VectorXd expected = A.transpose() * (A * A.transpose() + 0.09 * Eigen::MatrixXd::Identity(4, 4)).ldlt().solve(p.levels[0].b);
  EXPECT_LT((x - expected).norm(), 1e-12);
}

TEST(EhqpStatus, WrongShapeIsInvalidAndKeepsTheSolution) {
  Problem p = levels(3, {2});
  p.levels[0].A << 1, 1, 1, 0, 1, 1;
  p.levels[0].b << 6, 5;
  Ehqp solver(p);
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  const Eigen::VectorXd good = x;
  p.levels[0].b[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(p, x), Status::InvalidProblem);
  EXPECT_EQ(x, good);
  EXPECT_EQ(solver.solution(), good);
}

}  // namespace

// What eHQP ignores is counted at init and said once per process on stderr (mot/common/warnings.h).
TEST(EhqpConstraints, IgnoredInequalitiesAndBoundsAreCountedAndSaidOnce) {
  Problem p = levels(3, {1});
  p.levels[0].A << 1, 1, 1;
  p.levels[0].b << 10;
  p.global.resize(2, 3);
  p.global.C << 1, 0, 1, 0, 1, 0;
  p.global.lower << 20, -100;  // an equality (honoured) and an inequality (ignored)
  p.global.upper << 20, 100;
  p.lower_bound = Eigen::Vector3d(-1, -std::numeric_limits<double>::infinity(), -1);
  p.upper_bound = Eigen::Vector3d(1, std::numeric_limits<double>::infinity(), 1);
  ::testing::internal::CaptureStderr();
  Ehqp solver(p);
  Ehqp again(p);
  const std::string said = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(solver.ignoredInequalityRows(), 1);
  EXPECT_EQ(solver.ignoredBounds(), 2);  // x2 is unbounded
  const std::string text = "eHQP ignores this problem's 1 inequality rows, 2 variable bounds";
  EXPECT_NE(said.find(text), std::string::npos) << said;
  EXPECT_EQ(said.find(text), said.rfind(text)) << said;

  Problem equalities = levels(3, {1});
  equalities.levels[0].A << 1, 1, 1;
  Ehqp quiet(equalities);
  EXPECT_EQ(quiet.ignoredInequalityRows() + quiet.ignoredBounds(), 0);
}

// Infeasible and invalid problems: detected quickly, never loop, keep the previous solution.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "common/qp_reference.h"
#include "mot/qp/solver.h"
#include "mot/common/math.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;
using mot::kInf;

struct Small {
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(3, 3);
  Eigen::VectorXd g = Eigen::VectorXd::Constant(3, -1.0);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(0, 3);
  Eigen::VectorXd lA, uA;
  Eigen::VectorXd l = Eigen::VectorXd::Constant(3, -10.0), u = Eigen::VectorXd::Constant(3, 10.0);
  Status solve(Solver& s) { return s.solve(H, g, A, lA, uA, l, u); }
};

// Solves a good problem first so the tests can check that a failure leaves the solution alone.
Solver primed() {
  Solver s(3, 4);
  Small p;
  EXPECT_EQ(p.solve(s), Status::Optimal);
  EXPECT_TRUE(s.solution().isApprox(Eigen::Vector3d(1, 1, 1), 1e-9));
  return s;
}

TEST(QpStatus, ContradictoryBoundsAreInfeasibleWithoutIterating) {
  Solver s = primed();
  Small p;
  p.l[1] = 2.0;
  p.u[1] = 1.0;
  EXPECT_EQ(p.solve(s), Status::Infeasible);
  EXPECT_EQ(s.iterations(), 0);
  EXPECT_TRUE(s.solution().isApprox(Eigen::Vector3d(1, 1, 1), 1e-9));
}

TEST(QpStatus, ContradictoryRowSidesAreInfeasible) {
  Solver s = primed();
  Small p;
  p.A = Eigen::RowVector3d(1, 1, 0);
  p.lA = Eigen::VectorXd::Constant(1, 1.0);
  p.uA = Eigen::VectorXd::Constant(1, 0.0);
  EXPECT_EQ(p.solve(s), Status::Infeasible);
  EXPECT_EQ(s.iterations(), 0);
}

TEST(QpStatus, ContradictoryEqualitiesAreInfeasible) {
  Solver s = primed();
  Small p;
  p.A.resize(3, 3);
  p.A << 1, 1, 0, 0, 1, 1, 2, 2, 0;  // third row = 2·first with rhs 2·1 + 1: inconsistent
  p.lA = p.uA = Eigen::Vector3d(1, 0, 3);
  EXPECT_EQ(p.solve(s), Status::Infeasible);
  EXPECT_LE(s.iterations(), 1);
  EXPECT_TRUE(s.solution().isApprox(Eigen::Vector3d(1, 1, 1), 1e-9));
  // The same rows with a consistent right-hand side are fine (a dependent equality is dropped).
  p.lA = p.uA = Eigen::Vector3d(1, 0, 2);
  EXPECT_EQ(p.solve(s), Status::Optimal);
  const Eigen::Vector3d x = s.solution();
  EXPECT_NEAR(x[0] + x[1], 1.0, 1e-12);
  EXPECT_NEAR(x[1] + x[2], 0.0, 1e-12);
}

TEST(QpStatus, EqualityOutsideTheBoundsIsInfeasible) {
  Solver s = primed();
  Small p;
  p.A = Eigen::RowVector3d(1, 1, 1);
  p.lA = p.uA = Eigen::VectorXd::Constant(1, 40.0);  // at most 30 inside ±10
  EXPECT_EQ(p.solve(s), Status::Infeasible);
  EXPECT_LE(s.iterations(), 10);
}

TEST(QpStatus, OpposingInequalitiesAreInfeasible) {
  Solver s = primed();
  Small p;
  p.A.resize(2, 3);
  p.A << 1, -1, 0, -1, 1, 0;  // x0 − x1 ≥ 1 and x1 − x0 ≥ 1
  p.lA = Eigen::Vector2d(1, 1);
  p.uA = Eigen::Vector2d(kInf, kInf);
  EXPECT_EQ(p.solve(s), Status::Infeasible);
  EXPECT_LE(s.iterations(), 5);
}

TEST(QpStatus, RandomInfeasibleProblemsTerminate) {
  // Random rows pushed apart: every solve must end (Infeasible or Optimal) well inside the cap.
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  Solver s;
  int infeasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 5 + trial % 30, m = 2 * n;
    Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd g = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return normal(rng); });
    Eigen::VectorXd lA = Eigen::VectorXd::Constant(m, 5.0), uA = Eigen::VectorXd::Constant(m, kInf);
    Eigen::VectorXd l = Eigen::VectorXd::Constant(n, -1.0), u = Eigen::VectorXd::Constant(n, 1.0);
    const Status status = s.solve(H, g, A, lA, uA, l, u);
    ASSERT_TRUE(status == Status::Infeasible || status == Status::Optimal) << mot::qp::toString(status);
    EXPECT_LT(s.iterations(), 4 * (n + m));
    infeasible += status == Status::Infeasible;
  }
  EXPECT_GT(infeasible, 150);
}

TEST(QpStatus, InvalidInputsAreRejected) {
  Solver s = primed();
  Small p;
  p.g[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(p.solve(s), Status::InvalidProblem);
  Small q;
  q.l.resize(2);
  EXPECT_EQ(q.solve(s), Status::InvalidProblem);
  EXPECT_TRUE(s.solution().isApprox(Eigen::Vector3d(1, 1, 1), 1e-9));
}

TEST(QpStatus, IndefiniteHessianIsANumericalFailure) {
  Solver s = primed();
  Small p;
  p.H(1, 1) = -1.0;
  EXPECT_EQ(p.solve(s), Status::NumericalFailure);
}

TEST(QpStatus, IterationCapIsHonoured) {
  std::mt19937 rng(5);
  const auto qp = mot::testing::randomQp(rng, 40, mot::testing::QpKind::Inequality, true);
  Solver s;
  s.settings().max_iterations = 3;
  const Status status = s.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
  s.settings().max_iterations = 1000;
  Solver full;
  ASSERT_EQ(full.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);
  ASSERT_GT(full.iterations(), 3);
  EXPECT_EQ(status, Status::IterationLimit);
  EXPECT_LE(s.iterations(), 4);
}

}  // namespace

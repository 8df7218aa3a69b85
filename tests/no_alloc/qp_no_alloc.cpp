// The QP engine does not touch the heap in solve() once sized (after resize() or a first solve).
#include <gtest/gtest.h>

#include <random>

#include "common/alloc_counter.h"
#include "common/qp_reference.h"
#include "mot/qp/solver.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;
using mot::testing::AllocationCounter;

TEST(QpNoAlloc, SolveAfterTheFirstDoesNotAllocate) {
  std::mt19937 rng(9);
  for (auto kind : {mot::testing::QpKind::Mixed, mot::testing::QpKind::Degenerate, mot::testing::QpKind::BoundsOnly,
                    mot::testing::QpKind::EqualityOnly}) {
    for (int n : {8, 35, 80}) {
      auto qp = mot::testing::randomQp(rng, n, kind, n != 8);
      Solver solver;
      ASSERT_EQ(solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal);  // warm-up: sizes
      qp.g *= 1.01;
      {
        AllocationCounter counter;
        const Status warm = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
        solver.resetWarmStart();
        const Status cold = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
        EXPECT_EQ(counter.count(), 0u) << "n " << n << " kind " << int(kind);
        EXPECT_EQ(warm, Status::Optimal);
        EXPECT_EQ(cold, Status::Optimal);
      }
    }
  }
}

TEST(QpNoAlloc, LeastSquaresFormDoesNotAllocate) {
  // H = MᵀM + λI given by M, with fewer and with more rows than variables, and with variables M
  // does not touch (the QR's compressed path): warm, cold, with a changed M, and after resize().
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int n : {8, 35}) {
    for (int r : {n / 3, 2 * n}) {
      auto qp = mot::testing::randomQp(rng, n, mot::testing::QpKind::Mixed, false);
      Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(r, n, [&] { return normal(rng); });
      M.col(1).setZero();
      Solver solver;
      solver.resize(n, qp.m(), r);
      AllocationCounter counter;
      const Status first = solver.solveLeastSquares(M, 1e-6, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
      M *= 1.01;
      const Status warm = solver.solveLeastSquares(M, 1e-6, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
      solver.resetWarmStart();
      const Status cold = solver.solveLeastSquares(M, 1e-6, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
      EXPECT_EQ(counter.count(), 0u) << "n " << n << " r " << r;
      EXPECT_EQ(first, Status::Optimal);
      EXPECT_EQ(warm, Status::Optimal);
      EXPECT_EQ(cold, Status::Optimal);
    }
  }
}

TEST(QpNoAlloc, ResizeThenSmallerProblemsAndFailuresDoNotAllocate) {
  std::mt19937 rng(10);
  Solver solver(60, 120);
  for (int n : {60, 20, 45}) {
    auto qp = mot::testing::randomQp(rng, n, mot::testing::QpKind::Inequality, true);
    AllocationCounter counter;
    const Status status = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
    qp.lA.array() += 1e6;  // now infeasible
    qp.uA.setConstant(-1e6);
    const Status infeasible = solver.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
    EXPECT_EQ(counter.count(), 0u) << "n " << n;
    EXPECT_EQ(status, Status::Optimal);
    EXPECT_EQ(infeasible, Status::Infeasible);
  }
}

}  // namespace

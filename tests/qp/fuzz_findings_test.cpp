// Defects of mot::qp::Solver found by the libFuzzer harness tests/fuzz/qp_fuzzer.cpp, each as its minimal
// reproducer and regression test (all eight fixed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "mot/qp/solver.h"

namespace {

using mot::qp::Solver;
using mot::qp::Status;

// FOUND 1 (fixed): one equality, H singular (only εI regularised it). The harness took it for feasible and
// bounded; it is feasible but unbounded: on the plane 0.25x₁ + 1.125x₂ + 2x₃ = 1, d = (0, 2, −1.125) has Hd = 0
// and gᵀd = 0.875, so the objective falls without bound along −d. The engine answered Optimal once (the
// ε-problem's minimiser, at ‖x‖ ~ 1e9) and Infeasible with the row twice: both untrue. Now: Unbounded, in
// every form.
TEST(QpFuzzFindings, DuplicatedEqualityWithSingularHessianIsUnbounded) {
  const Eigen::MatrixXd H = Eigen::Vector3d(1, 0, 0).asDiagonal();
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(3);
  Eigen::MatrixXd A(2, 3);
  A << 0.25, 1.125, 2.0, 0.25, 1.125, 2.0;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(2), none;
  Solver once;
  EXPECT_EQ(once.solve(H, g, A.topRows(1), b.head(1), b.head(1), none, none), Status::Unbounded);
  Solver twice;
  EXPECT_EQ(twice.solve(H, g, A, b, b, none, none), Status::Unbounded);
  Solver least_squares;  // the same in the least-squares form, M = [1 0 0]
  const Eigen::MatrixXd M = Eigen::RowVector3d(1, 0, 0);
  EXPECT_EQ(least_squares.solveLeastSquares(M, 0.0, g, A, b, b, none, none), Status::Unbounded);
  // With g orthogonal to d (g = (1, 2, 1.125)·t for the plane's normal direction mix) it is bounded: Optimal.
  const Eigen::Vector3d g_bounded = A.row(0).transpose() + Eigen::Vector3d(1, 0, 0);
  EXPECT_EQ(twice.solve(H, g_bounded, A, b, b, none, none), Status::Optimal);
}

// FOUND 2 (fixed by the final check and the proximal passes): the second solve has the same H and A as the first (Optimal) one, so it reuses its factors and
// active set (solver.h, warm start), and returns Optimal with x(0) = −1.3125031 below l(0) = −1.3125: off by
// 3.1e-6, where feasibility_tolerance allows 1.3e-9. A cold solve of the same problem is within its bounds.
TEST(QpFuzzFindings, WarmSolveWithReusedFactorsKeepsTheBounds) {
  const Eigen::MatrixXd H = Eigen::MatrixXd::Constant(2, 2, 16.173828125);  // rank 1
  Eigen::MatrixXd A(3, 2);
  A << -2.84375, -2.84375, 8.53125, 8.53125, -25.59375, -25.59375;  // three parallel rows
  Eigen::VectorXd g1 = Eigen::VectorXd::Constant(2, -2.84375), lA1(3), uA1(3), l1(2), u1(2);
  lA1 << 13.861328125, -50.833984375, 145.564453125;
  uA1 << 18.486328125, -43.146484375, 150.939453125;
  l1 << -2.84375, -2.84375;
  u1 << 2.53125, 2.53125;
  Eigen::VectorXd g2 = Eigen::VectorXd::Constant(2, -1.3125), lA2(3), uA2(3), l2(2), u2(2);
  lA2 << 7.46484375, -22.39453125, 67.18359375;
  uA2 << 12.83984375, -17.01953125, 72.55859375;
  l2 << -1.3125, -3.625;
  u2 << 1, 1;
  auto boundExcess = [](const Eigen::VectorXd& x, const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
    return std::max((l - x).maxCoeff(), (x - u).maxCoeff());
  };
  Solver cold;
  ASSERT_EQ(cold.solve(H, g2, A, lA2, uA2, l2, u2), Status::Optimal);
  ASSERT_LE(boundExcess(cold.solution(), l2, u2), 1e-9);  // the cold answer is feasible

  Solver warm;
  ASSERT_EQ(warm.solve(H, g1, A, lA1, uA1, l1, u1), Status::Optimal);
  ASSERT_EQ(warm.solve(H, g2, A, lA2, uA2, l2, u2), Status::Optimal);
  EXPECT_LE(boundExcess(warm.solution(), l2, u2), 1e-9) << "x = " << warm.solution().transpose();
}

// FOUND 3 (fixed: resize keeps the last results; solver.h: "On anything but Optimal the previous solution, multipliers and active set are
// kept"): a failing solve larger than the solver's room resizes it first, which empties solution() (size 0).
TEST(QpFuzzFindings, FailedSolveThatGrowsKeepsThePreviousSolution) {
  Solver solver;
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(3, 3), A(0, 3);
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(3), none;
  ASSERT_EQ(solver.solve(H, g, A, none, none, none, none), Status::Optimal);
  const Eigen::VectorXd x = solver.solution();
  // 9 variables with a crossed bound: Infeasible.
  const Eigen::MatrixXd H9 = Eigen::MatrixXd::Identity(9, 9), A9(0, 9);
  const Eigen::VectorXd g9 = Eigen::VectorXd::Ones(9), l9 = Eigen::VectorXd::Ones(9), u9 = Eigen::VectorXd::Zero(9);
  ASSERT_EQ(solver.solve(H9, g9, A9, none, none, l9, u9), Status::Infeasible);
  ASSERT_EQ(solver.solution().size(), 3);
  EXPECT_EQ(solver.solution(), x);
}

// FOUND 4 (fixed by the final check and the proximal passes): a cold solve returns Optimal with the first row violated by 6.1e-5 (feasibility_tolerance allows
// 2.2e-8). H is singular (rank 1, along the equality's normal); the answer is x = −3.84375·(1, 1, 1), tight at
// the first row's lower side, and the solver's x lies 1e-5 beyond it along H's null space.
TEST(QpFuzzFindings, SingularHessianOptimalKeepsATightRow) {
  const Eigen::MatrixXd H = Eigen::MatrixXd::Constant(3, 3, 15.8203125);
  const Eigen::VectorXd g = Eigen::VectorXd::Constant(3, -3.84375), none;
  Eigen::MatrixXd A(2, 3);
  A << 5.625, 0, 0, 25.3125, 25.3125, 25.3125;
  const Eigen::Vector2d lA(-21.62109375, -291.884765625), uA(-5.68359375, -291.884765625);
  Solver solver;
  ASSERT_EQ(solver.solve(H, g, A, lA, uA, none, none), Status::Optimal);
  const Eigen::VectorXd Ax = A * solver.solution();
  EXPECT_GE(Ax(0), lA(0) - 1e-9 * std::abs(lA(0))) << "x = " << solver.solution().transpose();
  EXPECT_NEAR(Ax(1), lA(1), 1e-9 * std::abs(lA(1)));
}

// FOUND 5 (fixed: a skipped dependent equality is judged consistent within the rounding of a_jᵀx, not within
// an absolute 1e-8): M is 0 × 4 and λ = 0, so H = 0 and only εI = 1e-9·I bounds the problem; the equality
// row 0 appears three times, with 7 zero rows 0 = 0 and a fourth independent equality. g is not in the rows'
// span, so the real problem is feasible and unbounded. The ε-problem's minimiser lies at ‖x‖ ≈ 4e9, where
// a_jᵀx of a duplicate carries ~eps·Σ|a_ji x_i| ≈ 6e-6 of rounding: the duplicate read as inconsistent,
// and the answer was Infeasible on a feasible problem (the fuzzer's known defect 1).
TEST(QpFuzzFindings, DuplicatedEqualitiesAtAHugeRegularizedMinimiserAreConsistent) {
  const Eigen::MatrixXd M(0, 4);
  const Eigen::VectorXd g = Eigen::VectorXd::Constant(4, -4.0), none;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(11, 4);
  A.row(0) << 0.15625, -3.78125, 2.375, 0;
  A.row(1) = A.row(0);
  A.row(2) = A.row(0);
  A.row(3) << -0.96875, -0.1875, 0, -2.5625;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(11);
  b.head(4) << 5, 5, 5, 14.875;
  Solver solver;
  EXPECT_EQ(solver.solveLeastSquares(M, 0.0, g, A, b, b, none, none), Status::Unbounded);
  // The same with H definite (λ = 1): bounded, and the duplicates are met.
  ASSERT_EQ(solver.solveLeastSquares(M, 1.0, g, A, b, b, none, none), Status::Optimal);
  EXPECT_LE(((A * solver.solution()) - b).cwiseAbs().maxCoeff(), 1e-12);
  // Scaled up by 2^20 (the fuzzer's other form: large ‖a‖‖x‖ with H definite): still Optimal.
  const double s = 1048576.0;
  ASSERT_EQ(solver.solveLeastSquares(M, 1.0, s * g, s * A, s * b, s * b, none, none), Status::Optimal);
  EXPECT_LE(((s * A * solver.solution()) - s * b).cwiseAbs().maxCoeff(), 1e-9 * s * 14.875);
  // A genuinely inconsistent duplicate (5 against 5 + 1e-6) stays Infeasible.
  Eigen::VectorXd b_bad = b;
  b_bad(1) += 1e-6;
  EXPECT_EQ(solver.solveLeastSquares(M, 1.0, g, A, b_bad, b_bad, none, none), Status::Infeasible);
}

// FOUND 6 (fixed: the dual method does not chase a side violated by less than a_jᵀx's rounding): H = MᵀM has
// rank 1 of 7 and λ = 0, with five independent equalities, duplicates of one of them (rows 4, 8, 10, and row 5
// = 0.75·row 4) and a zero row. The real problem is feasible and unbounded; the ε-problem's minimiser lies at
// ‖x‖ ≈ 5e9. There a duplicate of an active row reads violated by ~1e-5 (rounding: eps·Σ|a|·‖x‖), it depends
// on the active rows, no step exists, and after two rescues the engine answered Infeasible.
TEST(QpFuzzFindings, ARowViolatedByRoundingAtAHugeMinimiserIsNotInfeasible) {
  Eigen::MatrixXd M(1, 7);
  M << 0, 0, 0.15625, -3.78125, 2.375, 0, 0;
  Eigen::VectorXd g(7);
  g << 1.96875, 0.96875, 2.96875, 1.6875, 1.15625, -4, -2.03125;
  Eigen::MatrixXd A(11, 7);
  const Eigen::RowVectorXd a4 = (Eigen::RowVectorXd(7) << -3, -0.46875, -1.75, -2.5625, -4, 0, 0).finished();
  A.row(0) = a4;
  A.row(1) = -4.0 * a4;
  A.row(2) = 0.5 * a4;
  A.row(3) << 0, 0, 0, -2.5, 0, 2.21875, -3.96875;
  A.row(4) = a4;
  A.row(5) = 0.75 * a4;
  A.row(6) << -0.71875, 0.53125, 0, 0, 0.96875, 3.125, 1.6875;
  A.row(7) << -2.0625, -0.0625, 0, 0, 0, -0.75, -2.28125;
  A.row(8) = a4;
  A.row(9).setZero();
  A.row(10) = a4;
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lA(11), uA(11);
  lA << -inf, -inf, -18.9814453125, -14.4462890625, -25.212890625, -18.90966796875, 12.7265625, -16.41015625,
      -25.212890625, 0, -25.212890625;
  uA << -15.400390625, 106.2265625, -12.6064453125, -14.4462890625, -25.212890625, -18.90966796875, 12.7265625,
      -16.41015625, -25.212890625, 0, -25.212890625;
  const Eigen::VectorXd none;
  Solver solver;
  EXPECT_EQ(solver.solveLeastSquares(M, 0.0, g, A, lA, uA, none, none), Status::Unbounded);
  // Bounded (λ = 1): Optimal, every row met.
  ASSERT_EQ(solver.solveLeastSquares(M, 1.0, g, A, lA, uA, none, none), Status::Optimal);
  const Eigen::VectorXd Ax = A * solver.solution();
  for (int i = 0; i < 11; ++i) {
    EXPECT_GE(Ax(i), lA(i) - 1e-9 * std::max(1.0, std::abs(lA(i)))) << i;
    EXPECT_LE(Ax(i), uA(i) + 1e-9 * std::max(1.0, std::abs(uA(i)))) << i;
  }
}

// FOUND 7 (fixed: a skipped dependent equality is judged by the data, b_j against Σ r_k b_k over the active
// rows it is a combination of, when x is too large for a_jᵀx to tell): only equalities, row 1 = ½ row 0 and
// seven copies of one row, H = MᵀM of rank 1, λ = 0. The real problem is feasible and unbounded; at the
// ε-problem's minimiser (‖x‖ ≈ 4.6e9) a copy's a_jᵀx missed b_j by more than even its rounding allowance,
// as the active copy itself is met only to a multiple of it: Infeasible, cold and warm.
TEST(QpFuzzFindings, DependentEqualitiesAreJudgedByTheirDataAtAHugeMinimiser) {
  Eigen::MatrixXd M(1, 7);
  M << 0, 0, 0.15625, -3.78125, 2.375, 0, 0;
  Eigen::VectorXd g(7);
  g << -2.46875, -3.3125, 0.90625, 2.28125, -1.28125, -1.3125, -0.375;
  Eigen::MatrixXd A(11, 7);
  A.row(0) << 1.6875, 0, 0, 0, 3.1875, 0.875, 0;
  A.row(1) = 0.5 * A.row(0);
  A.row(2) << -3.96875, 0.25, 0.25, 0.25, 0.25, 0.25, 0.25;
  for (int r : {3, 4, 5, 7, 8, 9, 10}) A.row(r).setConstant(0.25);
  A.row(6) << -3.875, 0, 0, 0, 0, 0, 0;
  Eigen::VectorXd b(11);
  b << -22.68359375, -11.341796875, 10.849609375, -5.234375, -5.234375, -5.234375, 14.7734375, -5.234375, -5.234375,
      -5.234375, -5.234375;
  const Eigen::VectorXd none;
  for (const bool warm : {false, true}) {
    Solver solver;
    solver.settings().warm_start = warm;
    EXPECT_EQ(solver.solveLeastSquares(M, 0.0, g, A, b, b, none, none), Status::Unbounded) << "warm " << warm;
    // Bounded (λ = 1): Optimal with every copy met; one copy moved by 1e-3 is Infeasible.
    ASSERT_EQ(solver.solveLeastSquares(M, 1.0, g, A, b, b, none, none), Status::Optimal);
    EXPECT_LE((A * solver.solution() - b).cwiseAbs().maxCoeff(), 1e-9 * 22.7);
    Eigen::VectorXd b_bad = b;
    b_bad(9) += 1e-3;
    EXPECT_EQ(solver.solveLeastSquares(M, 1.0, g, A, b_bad, b_bad, none, none), Status::Infeasible);
    EXPECT_EQ(solver.solveLeastSquares(M, 0.0, g, A, b_bad, b_bad, none, none), Status::Infeasible);
  }
}

// FOUND 8 (fixed: a dependent side that the active rows' data imply is not chased): an equality a x = 13.32,
// eleven copies of its row (one with the upper side 13.32), H = MᵀM of rank 3 of 5, λ = 0. The dual method
// met the equality only to ~1e-7 (x = Jy, J large with ε-regularised H), read the copy's side violated,
// found it dependent with no blocking row and, after two rescues, answered Infeasible; the problem is
// feasible and bounded.
TEST(QpFuzzFindings, ASideImpliedByTheActiveRowsDataIsNotInfeasible) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd M(3, 5);
  M << -1.9375, 0, -2.71875, 0, -0.25, 0.375, 0, 2.6875, -2.6875, -2.15625, 1.34375, -0.125, 0, -2.15625, 0;
  const Eigen::VectorXd g = Eigen::VectorXd::Constant(5, -2.75);
  Eigen::MatrixXd A(14, 5);
  for (int r = 0; r < 14; ++r) A.row(r) << 2.8125, -2.40625, -0.5, -2.71875, -2.03125;
  A.row(1) << 0, -2.15625, 0, 0, -2.625;
  A.row(12).setConstant(-2.625);
  Eigen::VectorXd lA = Eigen::VectorXd::Constant(14, -inf), uA = Eigen::VectorXd::Constant(14, inf);
  lA(10) = uA(10) = 13.3203125;
  lA(12) = 22.65625;
  uA(12) = 49.53125;
  lA(13) = -0.1171875;
  uA(13) = 13.3203125;
  const Eigen::VectorXd none;
  Solver solver;
  solver.settings().warm_start = false;
  ASSERT_EQ(solver.solveLeastSquares(M, 0.0, g, A, lA, uA, none, none), Status::Optimal);
  const Eigen::VectorXd x = solver.solution(), Ax = A * x;
  for (int i = 0; i < 14; ++i) {
    EXPECT_GE(Ax(i), lA(i) - 1e-9 * std::max(1.0, std::abs(lA(i)))) << i;
    EXPECT_LE(Ax(i), uA(i) + 1e-9 * std::max(1.0, std::abs(uA(i)))) << i;
  }
  // Stationarity on the real H (λ = 0, no ε), the test's own arithmetic.
  const Eigen::VectorXd residual = M.transpose() * (M * x) + g + A.transpose() * solver.rowMultipliers();
  EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-8 * (1 + g.cwiseAbs().maxCoeff())) << residual.transpose();
  // Moving the copy's side below the equality's value makes it Infeasible.
  uA(13) = 13.3;
  EXPECT_EQ(solver.solveLeastSquares(M, 0.0, g, A, lA, uA, none, none), Status::Infeasible);
}

}  // namespace

// The least-squares form H = MᵀM + λI: KKT conditions checked here, the same answer as the dense form
// of the same H and as ALGLIB, warm starts and factor reuse, and its bad inputs.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "common/qp_reference.h"
#include "mot/qp/solver.h"

namespace {
using mot::qp::Solver;
using mot::qp::Status;
using mot::testing::DenseQp;
using mot::testing::QpKind;

// M with r rows (fewer or more than n, some of them repeated or zero), and H = MᵀM + λI in qp.
Eigen::MatrixXd randomM(std::mt19937& rng, int r, int n) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(r, n, [&] { return normal(rng); });
  if (r > 2 && rng() % 3 == 0) M.row(r - 1) = M.row(0);  // dependent rows
  if (r > 3 && rng() % 4 == 0) M.row(1).setZero();
  return M;
}

Status solveLs(Solver& s, const Eigen::MatrixXd& M, double lambda, const DenseQp& qp) {
  return s.solveLeastSquares(M, lambda, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u);
}

TEST(QpLeastSquares, KktAndAgreementWithTheDenseFormAndAlglib) {
  std::mt19937 rng(31);
  const double lambdas[] = {1e-8, 1e-4, 1.0};
  Solver ls, dense;
  ls.settings().warm_start = dense.settings().warm_start = false;
  int compared = 0;
  for (int trial = 0; trial < 1400; ++trial) {
    const int n = 5 + static_cast<int>(rng() % 56);
    const int r = static_cast<int>(rng() % (2 * n + 1));
    const QpKind kind = mot::testing::kAllQpKinds[trial % 7];
    const double lambda = lambdas[(trial / 7) % 3];
    // Every variable bounded unless λ keeps x moderate: then the problem is well posed for any M.
    DenseQp qp = mot::testing::randomQp(rng, n, kind, lambda < 1.0 ? false : true);
    const Eigen::MatrixXd M = randomM(rng, r, n);
    qp.H = M.transpose() * M;
    qp.H.diagonal().array() += lambda;
    ASSERT_EQ(solveLs(ls, M, lambda, qp), Status::Optimal) << "trial " << trial;
    const auto e = mot::testing::kktError(qp, ls.settings().regularization, ls.solution(), ls.rowMultipliers(),
                                          ls.boundMultipliers());
    EXPECT_LT(e.stationarity, 1e-8) << "trial " << trial;
    EXPECT_LT(e.primal, 1e-8) << "trial " << trial;
    EXPECT_LT(e.dual, 1e-8) << "trial " << trial;
    EXPECT_LT(e.complementarity, 1e-8) << "trial " << trial;
    ASSERT_EQ(dense.solve(qp.H, qp.g, qp.A, qp.lA, qp.uA, qp.l, qp.u), Status::Optimal) << "trial " << trial;
    const double scale = 1.0 + dense.solution().lpNorm<Eigen::Infinity>();
    // Both are exact up to rounding of the same strictly convex problem, except where λ = 1e-8 makes
    // it ill-conditioned (the objectives then agree, the points to cond·eps).
    const double objective_gap = std::abs(ls.objective() - dense.objective()) / (1.0 + std::abs(dense.objective()));
    EXPECT_LT(objective_gap, 1e-9) << "trial " << trial;
    if (lambda >= 1e-4) {
      EXPECT_LT((ls.solution() - dense.solution()).lpNorm<Eigen::Infinity>() / scale, 1e-7) << "trial " << trial;
    }
    if (trial % 7 == 0 || trial % 5 == 0) {
      Eigen::VectorXd reference;
      double reference_objective = 0;
      ASSERT_TRUE(mot::testing::alglibSolve(qp, reference, &reference_objective));
      const double gap = mot::testing::qpObjective(qp, ls.solution()) - reference_objective;
      EXPECT_LT(gap / (1.0 + std::abs(reference_objective)), 1e-7) << "trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
}

TEST(QpLeastSquares, WarmStartAndFactorReuseGiveTheColdAnswer) {
  std::mt19937 rng(32);
  std::normal_distribution<double> normal;
  for (int n : {12, 35}) {
    DenseQp qp = mot::testing::randomQp(rng, n, QpKind::Mixed, false);
    Eigen::MatrixXd M = randomM(rng, n / 2, n);
    const Eigen::MatrixXd dM = randomM(rng, n / 2, n);
    const Eigen::VectorXd dg = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    Solver warm, cold;
    cold.settings().warm_start = false;
    long warm_iterations = 0, cold_iterations = 0;
    for (int step = 0; step < 60; ++step) {
      qp.g += 0.01 * dg;
      if (step % 2 == 0) M += 0.002 * dM;  // every other step only g changes: the factors are reused
      ASSERT_EQ(solveLs(warm, M, 1e-6, qp), Status::Optimal);
      ASSERT_EQ(solveLs(cold, M, 1e-6, qp), Status::Optimal);
      EXPECT_LT((warm.solution() - cold.solution()).lpNorm<Eigen::Infinity>(), 1e-8) << "step " << step;
      if (step > 0) {
        warm_iterations += warm.iterations();
        cold_iterations += cold.iterations();
      }
    }
    EXPECT_LT(warm_iterations, cold_iterations / 2) << "n " << n;
  }
}

TEST(QpLeastSquares, QrOfMtIsAvailableAndComplete) {
  std::mt19937 rng(33);
  for (const bool zero_columns : {false, true}) {
    Eigen::MatrixXd M = randomM(rng, 4, 9);
    if (zero_columns) {  // variables M does not touch: the QR leaves them out of its reflectors
      M.col(2).setZero();
      M.col(7).setZero();
    }
    const Eigen::VectorXd g = Eigen::VectorXd::LinSpaced(9, -1, 1);
    Solver s;
    const Eigen::VectorXd l = Eigen::VectorXd::Constant(9, -1), u = Eigen::VectorXd::Constant(9, 1);
    ASSERT_EQ(s.solveLeastSquares(M, 1e-3, g, l, u), Status::Optimal);
    const auto& qr = s.leastSquaresQr();
    EXPECT_EQ(qr.rows(), 9);
    EXPECT_EQ(qr.cols(), 4);
    // Q̂ is orthogonal, Q̂ᵀMᵀP is R (zero below its rows), and its last columns span null(M): by
    // applying it to the identity, by its trailing columns, and on vectors.
    Eigen::MatrixXd Q(9, 9);
    Eigen::VectorXd w(9);
    qr.applyQOnTheRight(Eigen::MatrixXd::Identity(9, 9), Q, w);
    EXPECT_LT((Q.transpose() * Q - Eigen::MatrixXd::Identity(9, 9)).norm(), 1e-13);
    const int rank = qr.pivotsAbove(1e-9);
    EXPECT_EQ(rank, Eigen::FullPivLU<Eigen::MatrixXd>(M).rank());
    EXPECT_LT((M * Q.rightCols(9 - rank)).norm(), 1e-12);
    EXPECT_LT((Q.transpose() * M.transpose()).bottomRows(9 - rank).norm(), 1e-12);
    Eigen::MatrixXd N(9, 9 - rank);
    qr.trailingColumns(rank, N);
    EXPECT_LT((N - Q.rightCols(9 - rank)).norm(), 1e-13);
    Eigen::MatrixXd QI = Eigen::MatrixXd::Identity(9, 9);
    qr.applyQOnTheLeft(QI);
    EXPECT_LT((QI - Q).norm(), 1e-13);
    Eigen::VectorXd v = g, vt = g;
    qr.applyQ(v);
    qr.applyQt(vt);
    EXPECT_LT((v - Q * g).norm(), 1e-13);
    EXPECT_LT((vt - Q.transpose() * g).norm(), 1e-13);
    // And the solution is the one of the dense form of the same H.
    Eigen::MatrixXd H = M.transpose() * M;
    H.diagonal().array() += 1e-3;
    Solver dense;
    ASSERT_EQ(dense.solve(H, g, l, u), Status::Optimal);
    EXPECT_LT((s.solution() - dense.solution()).norm(), 1e-9);
  }
}

TEST(QpLeastSquares, BadInputsAreRefused) {
  Solver s;
  const Eigen::MatrixXd M = Eigen::MatrixXd::Ones(2, 3);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(3), none(0);
  EXPECT_EQ(s.solveLeastSquares(M, -1.0, g, none, none), Status::InvalidProblem);
  EXPECT_EQ(s.solveLeastSquares(M, std::nan(""), g, none, none), Status::InvalidProblem);
  EXPECT_EQ(s.solveLeastSquares(M, 1.0, Eigen::VectorXd::Zero(2), none, none), Status::InvalidProblem);
  Eigen::MatrixXd bad = M;
  bad(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(s.solveLeastSquares(bad, 1.0, g, none, none), Status::InvalidProblem);
  // λ = ε = 0 with a singular MᵀM: no definite factor, reported, not a crash.
  s.settings().regularization = 0.0;
  EXPECT_EQ(s.solveLeastSquares(M, 0.0, g, none, none), Status::NumericalFailure);
}

TEST(QpLeastSquares, SemiDefiniteProblemsAreSolvedOrUnbounded) {
  // λ = 0, singular MᵀM, the default ε: ε is only in the factor, the proximal passes remove it.
  Solver s;
  const Eigen::MatrixXd M = Eigen::MatrixXd::Ones(2, 3);
  const Eigen::VectorXd none(0);
  // g = 0: x = 0 is optimal.
  ASSERT_EQ(s.solveLeastSquares(M, 0.0, Eigen::VectorXd::Zero(3), none, none), Status::Optimal);
  EXPECT_LT(s.solution().norm(), 1e-12);
  // g off the range of Mᵀ: the objective falls without bound along (−1, 1, 0).
  const Eigen::Vector3d tilted(1.0, -1.0, 0.0);
  EXPECT_EQ(s.solveLeastSquares(M, 0.0, tilted, none, none), Status::Unbounded);
  // In a box it has a solution again, at the box along that direction, and no ε bias: (−1, 1, 0) exactly.
  const Eigen::Vector3d lo = Eigen::Vector3d::Constant(-1.0), hi = Eigen::Vector3d::Constant(1.0);
  ASSERT_EQ(s.solveLeastSquares(M, 0.0, tilted, lo, hi), Status::Optimal);
  EXPECT_NEAR(s.solution()[0], -1.0, 1e-12);
  EXPECT_NEAR(s.solution()[2], 0.0, 1e-12);
  EXPECT_NEAR(s.solution()[1], 1.0, 1e-12);
}

}  // namespace

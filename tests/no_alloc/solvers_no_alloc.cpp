// iHQP and eHQP do not touch the heap in solve() after init() and a first solve.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "common/alloc_counter.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"

namespace {
using mot::solvers::Problem;
using mot::solvers::Status;
using mot::testing::AllocationCounter;

// A whole-body-IK-shaped problem: 35 variables, levels of 12, 3, 12 and 29 rows (one weighted, one
// rank-deficient), a local and a global constraint block, bounds.
Problem wholeBodyLike(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  auto gaussian = [&](int r, int c) { return Eigen::MatrixXd(Eigen::MatrixXd::NullaryExpr(r, c, [&] { return normal(rng); })); };
  Problem p;
  p.n = 35;
  for (int rows : {12, 3, 12, 29}) {
    p.levels.emplace_back();
    p.levels.back().resize(rows, 35, rows == 3 ? 2 : 0);
    p.levels.back().A = gaussian(rows, 35);
    p.levels.back().b = gaussian(rows, 1);
  }
  p.levels[2].A = gaussian(12, 4) * gaussian(4, 35);
  const Eigen::MatrixXd S = gaussian(3, 3);
  p.levels[1].W = S * S.transpose() + Eigen::Matrix3d::Identity();
  p.levels[1].constraints.C = gaussian(2, 35);
  p.levels[1].constraints.lower.setConstant(-0.5);
  p.levels[1].constraints.upper.setConstant(0.5);
  p.global.resize(3, 35);
  p.global.C = gaussian(3, 35);
  p.global.lower << -1, -1, 0.2;
  p.global.upper << 1, 1, 0.2;
  p.lower_bound = Eigen::VectorXd::Constant(35, -0.3);
  p.upper_bound = Eigen::VectorXd::Constant(35, 0.3);
  return p;
}

// A first solve sizes everything; the next five cycles (targets moving) must not touch the heap.
template <class Solver>
void expectCyclesDoNotAllocate(Solver& solver, Problem& p, Eigen::VectorXd& x) {
  ASSERT_EQ(solver.solve(p, x), Status::Optimal);
  for (int cycle = 0; cycle < 5; ++cycle) {
    for (auto& level : p.levels) level.b *= 1.01;
    AllocationCounter counter;
    const Status status = solver.solve(p, x);
    EXPECT_EQ(counter.count(), 0u) << "cycle " << cycle;
    EXPECT_EQ(status, Status::Optimal);
  }
}

TEST(SolversNoAlloc, IhqpSolveDoesNotAllocate) {
  std::mt19937 rng(1);
  Problem p = wholeBodyLike(rng);
  mot::solvers::Ihqp solver(p);
  Eigen::VectorXd x;
  expectCyclesDoNotAllocate(solver, p, x);
  {  // reading the multipliers of every level into sized vectors does not allocate
    std::vector<Eigen::VectorXd> rows;
    for (int l = 0; l < 4; ++l) rows.emplace_back(solver.levelMultiplierRows(l));
    Eigen::VectorXd bounds(35);
    AllocationCounter counter;
    for (int l = 0; l < 4; ++l) EXPECT_TRUE(solver.levelMultipliers(l, rows[static_cast<std::size_t>(l)], bounds));
    EXPECT_EQ(counter.count(), 0u);
  }
  // A failing cycle does not allocate either.
  p.lower_bound[0] = 1.0;
  AllocationCounter counter;
  EXPECT_EQ(solver.solve(p, x), Status::Infeasible);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(SolversNoAlloc, EhqpSolveDoesNotAllocate) {
  std::mt19937 rng(2);
  Problem p = wholeBodyLike(rng);
  for (mot::solvers::EhqpOptions options : {mot::solvers::EhqpOptions{}, mot::solvers::EhqpOptions{1e-9, 0.1}}) {
    mot::solvers::Ehqp solver(p, options);
    Eigen::VectorXd x;
    expectCyclesDoNotAllocate(solver, p, x);
  }
}

}  // namespace

// AutoStack's safe fallback on an inverse-dynamics x = [q̈ ; wrenches]: q̈ is the bounds' point nearest zero,
// as for any x; the wrench blocks keep the last Optimal solution's wrenches (zero before there was one).
// Closed loop: tests/sim/inverse_dynamics_sim_test.cpp (AFailedCycleKeepsTheWeightOnTheFeet).
#include <gtest/gtest.h>

#include "common/id_problem.h"
#include "mot/solvers/ihqp.h"

using mot::solvers::Status;

TEST(SafeFallback, InverseDynamicsKeepsTheLastGoodWrenches) {
  mot::testing::IdProblem p;
  const int nv = p.model->nv(), w = p.layout.offset("wrench:l_sole");
  p.stack->update();
  // A failure before any good solution: every coordinate nearest zero, the wrenches too.
  Eigen::VectorXd x = Eigen::VectorXd::Constant(p.layout.n(), 7.0);
  EXPECT_TRUE(p.stack->afterSolve(Status::Infeasible, x));
  Eigen::VectorXd nearest_zero(p.layout.n());
  p.stack->safeFallback(nearest_zero);
  EXPECT_EQ(x, nearest_zero);
  EXPECT_EQ(x.segment(w, 12).norm(), 0.0);

  mot::solvers::Ihqp solver(p.stack->problem(), mot::testing::IdProblem::solverOptions());
  Eigen::VectorXd good;
  ASSERT_EQ(solver.solve(p.stack->problem(), good), Status::Optimal);
  EXPECT_FALSE(p.stack->afterSolve(Status::Optimal, good));
  EXPECT_GT(good.segment(w, 12).norm(), 100.0);  // the robot's weight, ~300 N

  for (Status failure : {Status::Infeasible, Status::IterationLimit, Status::NumericalFailure}) {
    x = Eigen::VectorXd::Constant(p.layout.n(), -3.0);
    EXPECT_TRUE(p.stack->afterSolve(failure, x));
    EXPECT_EQ(x.segment(w, 12), good.segment(w, 12)) << mot::solvers::toString(failure);
    EXPECT_EQ(x.head(nv), nearest_zero.head(nv));
  }
  // A NaN in an "Optimal" x is a failure too, and does not become the last good one.
  x = good;
  x[w + 2] = std::nan("");
  EXPECT_TRUE(p.stack->afterSolve(Status::Optimal, x));
  EXPECT_EQ(x.segment(w, 12), good.segment(w, 12));
}

// A whole control cycle of the squat stack (model update + stack update + solve + integrate) allocates
// nothing, with iHQP and with eHQP.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "common/squat_problem.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"

namespace {

template <class Solver>
void expectNoAllocation() {
  mot::testing::SquatProblem p;
  Solver solver(p.stack->problem());
  Eigen::VectorXd q = p.q0, v = Eigen::VectorXd::Zero(p.model->nv());
  auto cycle = [&](int k) {
    p.setTime(k * mot::testing::SquatProblem::kDt);
    p.update(q);
    solver.solve(p.stack->problem(), v);
    p.model->integrate(q, v, mot::testing::SquatProblem::kDt, q);
  };
  for (int k = 0; k < 10; ++k) cycle(k);  // warm-up
  mot::testing::AllocationCounter counter;
  for (int k = 10; k < 3000; ++k) cycle(k);  // through the knee reaching its limit (active set changes)
  EXPECT_EQ(counter.count(), 0u);
}

TEST(SquatCycleNoAlloc, Ihqp) { expectNoAllocation<mot::solvers::Ihqp>(); }
TEST(SquatCycleNoAlloc, Ehqp) { expectNoAllocation<mot::solvers::Ehqp>(); }

}  // namespace

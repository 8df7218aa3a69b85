// A whole control cycle of the squat stack (model update + stack update + solve + integrate) allocates
// nothing, with iHQP and with eHQP, and as one AutoStack::step; so does the run summary's per-level watch (mot/stack/level_watch.h).
#include <gtest/gtest.h>

#include <type_traits>

#include "common/alloc_counter.h"
#include "common/squat_problem.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/level_watch.h"

namespace {

template <class Solver>
void expectNoAllocation() {
  mot::testing::SquatProblem p;
  Solver solver(p.stack->problem());
  const mot::solvers::Ihqp* ihqp = nullptr;
  if constexpr (std::is_same_v<Solver, mot::solvers::Ihqp>) ihqp = &solver;
  mot::stack::LevelWatch watch(*p.stack, ihqp);
  Eigen::VectorXd q = p.q0, v = Eigen::VectorXd::Zero(p.model->nv());
  auto cycle = [&](int k) {
    const double t = k * mot::testing::SquatProblem::kDt;
    p.setTime(t);
    p.update(q);
    const auto status = solver.solve(p.stack->problem(), v);
    watch.add(*p.stack, ihqp, status, t, v);
    p.model->integrate(q, v, mot::testing::SquatProblem::kDt, q);
  };
  for (int k = 0; k < 10; ++k) cycle(k);  // warm-up
  mot::testing::AllocationCounter counter;
  for (int k = 10; k < 3000; ++k) cycle(k);  // through the knee reaching its limit (active set changes)
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(watch.cycles(), 3000);
  // With iHQP the watch saw the knee stop the CoM (eHQP ignores the limits: attained throughout).
  if (ihqp) {
    EXPECT_GT(watch.levels().at(1).unattained, 0);
  }
}

TEST(SquatCycleNoAlloc, Ihqp) { expectNoAllocation<mot::solvers::Ihqp>(); }

// The one-call cycle: AutoStack::step (update, solve, the after-solve hooks, the fallback when one fails).
TEST(SquatCycleNoAlloc, Step) {
  mot::testing::SquatProblem p;
  mot::solvers::Ihqp solver(p.stack->problem());
  Eigen::VectorXd q = p.q0, v = Eigen::VectorXd::Zero(p.model->nv());
  auto cycle = [&](int k) {
    p.setTime(k * mot::testing::SquatProblem::kDt);
    p.model->setJointPosition(q);
    p.model->update();
    p.stack->step(solver, v);
    p.model->integrate(q, v, mot::testing::SquatProblem::kDt, q);
  };
  for (int k = 0; k < 10; ++k) cycle(k);
  mot::testing::AllocationCounter counter;
  for (int k = 10; k < 3000; ++k) cycle(k);
  EXPECT_EQ(counter.count(), 0u);
}
TEST(SquatCycleNoAlloc, Ehqp) { expectNoAllocation<mot::solvers::Ehqp>(); }

}  // namespace

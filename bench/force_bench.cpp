// The two-rocks contact-force problem (COMAN, 2 contacts, friction cones + wrench limits), solved
// repeatedly: stack update + iHQP solve per cycle. Target ≤ 5 µs.
#include <benchmark/benchmark.h>

#include <memory>

#include "common/two_rocks_problem.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/force/com.h"

namespace {

void BM_TwoRocks_UpdateSolve(benchmark::State& state) {
  mot::testing::TwoRocksProblem rocks;
  const auto& contacts = *rocks.contacts;
  auto com = std::make_shared<mot::tasks::force::CoM>(rocks.contacts);
  auto cones = std::make_shared<mot::constraints::force::FrictionCones>(
      rocks.contacts, 0.5, mot::constraints::force::ConeLinearization::PerAxis);
  auto limits = std::make_shared<mot::constraints::force::WrenchLimits>(rocks.contacts, 300.0);
  mot::stack::AutoStack stack(com << (cones + limits));
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), mot::testing::TwoRocksProblem::solverOptions());
  Eigen::VectorXd x(contacts.n());
  for (auto _ : state) {
    stack.update();
    benchmark::DoNotOptimize(solver.solve(stack.problem(), x));
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_TwoRocks_UpdateSolve)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

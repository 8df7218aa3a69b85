// What the diagnostics cost when they are on (mot/stack/diagnostics.h, mot/stack/level_watch.h), beside the
// squat cycle they explain (model + stack update + iHQP solve, BM_SquatCycle_iHQP in squat_bench.cpp), over
// the same recorded squat (the knee reaches its limit at 2.13 s, then the levels below are held):
//   - BM_Diagnostics_LevelWatch: the run summary's per-cycle watch (LevelWatch::add) alone, allocation-free;
//   - BM_Diagnostics_Diagnose: a full diagnose() (names, multipliers per level), as mot solve makes it once;
//   - BM_Diagnostics_Conflict: diagnose() of an Infeasible level, with its elastic phase-one.
// Off, they cost nothing: nothing runs unless called (the cycle's no-allocation tests run without them).
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "common/knee_conflict.h"
#include "common/squat_problem.h"
#include "cycle_stats.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/diagnostics.h"
#include "mot/stack/level_watch.h"

namespace {

using mot::testing::SquatProblem;

// The squat's states and answers, recorded once: every benchmark sees the same cycles.
struct Recorded {
  std::vector<Eigen::VectorXd> q, v;
};
const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded out;
    SquatProblem p;
    mot::solvers::Ihqp solver(p.stack->problem());
    Eigen::VectorXd q = p.q0, v = Eigen::VectorXd::Zero(p.model->nv());
    for (int k = 0; k < 4000; ++k) {
      p.setTime(k * SquatProblem::kDt);
      p.update(q);
      solver.solve(p.stack->problem(), v);
      out.q.push_back(q);
      out.v.push_back(v);
      p.model->integrate(q, v, SquatProblem::kDt, q);
    }
    return out;
  }();
  return r;
}

// Times `what(i)` per cycle i, after the cycle's update and solve (not timed).
template <class F>
void timeAfterSolve(benchmark::State& state, F what) {
  const auto& r = recorded();
  SquatProblem p;
  mot::solvers::Ihqp solver(p.stack->problem());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(p.model->nv());
  mot::stack::LevelWatch watch(*p.stack, &solver);
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % r.q.size();
    state.PauseTiming();
    p.setTime(static_cast<double>(i) * SquatProblem::kDt);
    p.update(r.q[i]);
    const auto status = solver.solve(p.stack->problem(), v);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    what(p, solver, watch, status, static_cast<double>(i) * SquatProblem::kDt, v);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  mot::bench::reportCycles(state, us);
}

void BM_Diagnostics_LevelWatch(benchmark::State& state) {
  timeAfterSolve(state, [](SquatProblem& p, const mot::solvers::Ihqp& solver, mot::stack::LevelWatch& watch,
                           mot::solvers::Status status, double t, const Eigen::VectorXd& v) {
    watch.add(*p.stack, &solver, status, t, v);
  });
}
BENCHMARK(BM_Diagnostics_LevelWatch)->Unit(benchmark::kMicrosecond)->Iterations(8000)->Repetitions(3)->ReportAggregatesOnly(true);

void BM_Diagnostics_Diagnose(benchmark::State& state) {
  const std::vector<std::string> labels{"Feet", "CoM", "Wrists", "Posture"};
  timeAfterSolve(state, [&](SquatProblem& p, const mot::solvers::Ihqp& solver, mot::stack::LevelWatch&,
                            mot::solvers::Status status, double, const Eigen::VectorXd& v) {
    benchmark::DoNotOptimize(mot::stack::diagnose(*p.stack, solver, status, v, labels, p.model->vNames()));
  });
}
BENCHMARK(BM_Diagnostics_Diagnose)->Unit(benchmark::kMicrosecond)->Iterations(4000)->Repetitions(3)->ReportAggregatesOnly(true);

// A knee equality at half its speed limit against VelocityLimits at 10 %: Infeasible, the conflict from the
// elastic phase-one (tests/stack/diagnostics_test.cpp's first case).
void BM_Diagnostics_Conflict(benchmark::State& state) {
  mot::testing::KneeConflict knee(0.5, 0.1);
  const auto& stack = *knee.stack;
  mot::solvers::Ihqp solver(stack.problem());
  Eigen::VectorXd v;
  const auto status = solver.solve(stack.problem(), v);
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(mot::stack::diagnose(stack, solver, status, v, {"Posture"}, knee.model->vNames()));
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  mot::bench::reportCycles(state, us);
}
BENCHMARK(BM_Diagnostics_Conflict)->Unit(benchmark::kMicrosecond)->Iterations(300)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

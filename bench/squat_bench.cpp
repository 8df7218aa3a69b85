// One control cycle of the paper's squat stack on COMAN (model update + stack update + iHQP solve), beside
// the model update alone and the model + stack update, over the squat's first 4 s (the knee reaches its
// limit at 2.13 s; after it, the arms and waist work against their velocity limits and the active sets
// change every cycle, so those cycles cost several times the quiet ones: see median_us against mean_us).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "common/squat_problem.h"
#include "cycle_stats.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"

namespace {

using mot::testing::SquatProblem;

// The configurations of a real squat, recorded once, so every benchmark sees the same cycles.
const std::vector<Eigen::VectorXd>& trajectory() {
  static const std::vector<Eigen::VectorXd> qs = [] {
    SquatProblem p;
    mot::solvers::Ihqp solver(p.stack->problem());
    Eigen::VectorXd q = p.q0, v = Eigen::VectorXd::Zero(p.model->nv());
    std::vector<Eigen::VectorXd> out;
    for (int k = 0; k < 4000; ++k) {
      p.setTime(k * SquatProblem::kDt);
      p.update(q);
      solver.solve(p.stack->problem(), v);
      out.push_back(q);
      p.model->integrate(q, v, SquatProblem::kDt, q);
    }
    return out;
  }();
  return qs;
}

using mot::bench::reportCycles;

template <class Solver>
void BM_SquatCycle(benchmark::State& state) {
  const auto& qs = trajectory();
  SquatProblem p;
  Solver solver(p.stack->problem());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(p.model->nv());
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t k = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t i = k++ % qs.size();
    p.setTime(static_cast<double>(i) * SquatProblem::kDt);
    p.update(qs[i]);
    benchmark::DoNotOptimize(solver.solve(p.stack->problem(), v));
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  reportCycles(state, us);
}
BENCHMARK(BM_SquatCycle<mot::solvers::Ihqp>)->Name("BM_SquatCycle_iHQP")->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_SquatCycle<mot::solvers::Ehqp>)->Name("BM_SquatCycle_eHQP")->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);

void BM_SquatModelUpdateOnly(benchmark::State& state) {
  const auto& qs = trajectory();
  SquatProblem p;
  std::size_t k = 0;
  for (auto _ : state) {
    p.model->setJointPosition(qs[k++ % qs.size()]);
    p.model->update();
  }
}
BENCHMARK(BM_SquatModelUpdateOnly)->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);

void BM_SquatStackUpdateOnly(benchmark::State& state) {
  const auto& qs = trajectory();
  SquatProblem p;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t k = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    p.update(qs[k++ % qs.size()]);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  reportCycles(state, us);
}
BENCHMARK(BM_SquatStackUpdateOnly)->Name("BM_SquatModelAndStackUpdate")->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

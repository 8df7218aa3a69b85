// One control cycle of the paper's squat stack on COMAN (model update + stack update + iHQP solve), beside
// the model update alone and the solve alone, over the squat's first 4 s (the knee reaches its limit).
#include <benchmark/benchmark.h>

#include "common/squat_problem.h"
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

template <class Solver>
void BM_SquatCycle(benchmark::State& state) {
  const auto& qs = trajectory();
  SquatProblem p;
  Solver solver(p.stack->problem());
  Eigen::VectorXd v = Eigen::VectorXd::Zero(p.model->nv());
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % qs.size();
    p.setTime(static_cast<double>(i) * SquatProblem::kDt);
    p.update(qs[i]);
    benchmark::DoNotOptimize(solver.solve(p.stack->problem(), v));
  }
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
  std::size_t k = 0;
  for (auto _ : state) p.update(qs[k++ % qs.size()]);
}
BENCHMARK(BM_SquatStackUpdateOnly)->Name("BM_SquatModelAndStackUpdate")->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

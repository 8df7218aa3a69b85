// The hard QP suite (tests/common/qp_suite.h: large-norm, LP-like, semi-definite, badly scaled, degenerate,
// infeasible; n 10–120, up to 3n rows) at each accuracy of qpbenchmark (1e-9, 1e-6, 1e-3), cold solves.
// Counters: solved (Optimal and within the accuracy by the independent judge), lies (Optimal but not
// within it: must be 0), false_infeasible (Infeasible or Unbounded on a feasible bounded problem), and the
// time per problem (median, p90, p99, max, µs).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "common/qp_suite.h"
#include "mot/qp/solver.h"

namespace {

void BM_QpHardSuite(benchmark::State& state) {
  const double accuracy = state.range(0) == 0 ? 1e-9 : (state.range(0) == 1 ? 1e-6 : 1e-3);
  static const auto suite = mot::testing::hardQpSuite(2026, 40, 120);
  std::vector<double> times;
  int solved = 0, lies = 0, false_infeasible = 0, infeasible_right = 0;
  for (auto _ : state) {
    times.clear();
    solved = lies = false_infeasible = infeasible_right = 0;
    for (const auto& p : suite) {
      mot::qp::Solver solver;
      solver.settings().warm_start = false;
      solver.settings().absolute_tolerances = true;  // the engine told the accuracy it is judged at
      solver.settings().feasibility_tolerance = accuracy;
      solver.settings().optimality_tolerance = accuracy;
      solver.settings().max_iterations = 10000;
      solver.resize(p.qp.n(), p.qp.m());
      const auto t0 = std::chrono::steady_clock::now();
      const auto status = solver.solve(p.qp.H, p.qp.g, p.qp.A, p.qp.lA, p.qp.uA, p.qp.l, p.qp.u);
      times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      using mot::qp::Status;
      if (!p.feasible) {
        infeasible_right += status == Status::Infeasible;
        lies += status == Status::Optimal;
        continue;
      }
      if (status == Status::Optimal) {
        const auto r = mot::testing::judge(p.qp, solver.solution(), solver.rowMultipliers(), solver.boundMultipliers());
        (r.within(accuracy) ? solved : lies) += 1;
      } else if (status == Status::Infeasible || status == Status::Unbounded) {
        ++false_infeasible;
      }
    }
  }
  std::sort(times.begin(), times.end());
  auto at = [&](double f) { return times[static_cast<std::size_t>(f * static_cast<double>(times.size() - 1))]; };
  const double feasible = static_cast<double>(suite.size()) * 5.0 / 6.0;
  state.counters["solved_pct"] = 100.0 * solved / feasible;
  state.counters["infeasible_found_pct"] = 100.0 * infeasible_right / (static_cast<double>(suite.size()) - feasible);
  state.counters["lies"] = lies;
  state.counters["false_infeasible"] = false_infeasible;
  state.counters["median_us"] = at(0.5);
  state.counters["p90_us"] = at(0.9);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = times.back();
}
BENCHMARK(BM_QpHardSuite)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

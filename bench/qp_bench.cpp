// The QP engine (cold and warm) on random dense problems, and a 4-level iHQP / eHQP step shaped like
// whole-body IK (35 variables; 12 + 3 + 12 + 29 rows; bounds on every variable, some active).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <limits>
#include <random>
#include <type_traits>

#include "mot/qp/solver.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "mot/common/math.h"

namespace {
using mot::kInf;

Eigen::MatrixXd gaussian(std::mt19937& rng, int rows, int cols) {
  std::normal_distribution<double> normal;
  return Eigen::MatrixXd::NullaryExpr(rows, cols, [&] { return normal(rng); });
}

// A PD problem with n variables, n/2 general rows (two-sided) and bounds; the unconstrained minimum
// lies far outside, so that the optimum has about 20–40 active rows and bounds.
struct Dense {
  Eigen::MatrixXd H, A;
  Eigen::VectorXd g, lA, uA, l, u;
};

Dense denseProblem(int n) {
  std::mt19937 rng(static_cast<unsigned>(n));
  Dense p;
  const Eigen::MatrixXd M = gaussian(rng, n, n);
  p.H = M.transpose() * M / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = gaussian(rng, n, 1) * 3.0;
  const int m = n / 2;
  p.A = gaussian(rng, m, n);
  p.lA = Eigen::VectorXd::Constant(m, -1.0);
  p.uA = Eigen::VectorXd::Constant(m, 1.0);
  p.l = Eigen::VectorXd::Constant(n, -0.5);
  p.u = Eigen::VectorXd::Constant(n, 0.5);
  return p;
}

void QpCold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Dense p = denseProblem(n);
  mot::qp::Solver solver(n, static_cast<int>(p.A.rows()));
  solver.settings().warm_start = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(p.H, p.g, p.A, p.lA, p.uA, p.l, p.u));
  }
  state.counters["active"] = solver.activeCount();
  state.counters["iterations"] = solver.iterations();
}

void QpWarm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  Dense p = denseProblem(n);
  std::mt19937 rng(1);
  const Eigen::VectorXd dg = gaussian(rng, n, 1) * 1e-3;
  mot::qp::Solver solver(n, static_cast<int>(p.A.rows()));
  solver.solve(p.H, p.g, p.A, p.lA, p.uA, p.l, p.u);
  double sign = 1.0;
  for (auto _ : state) {
    p.g += sign * dg;  // a control cycle's small change in the target
    sign = -sign;
    benchmark::DoNotOptimize(solver.solve(p.H, p.g, p.A, p.lA, p.uA, p.l, p.u));
  }
  state.counters["active"] = solver.activeCount();
  state.counters["iterations"] = solver.iterations();
}

mot::solvers::Problem wholeBodyIk() {
  std::mt19937 rng(42);
  mot::solvers::Problem p;
  p.n = 35;
  const Eigen::VectorXd x_target = gaussian(rng, 35, 1);
  for (int rows : {12, 3, 12, 29}) {
    p.levels.emplace_back();
    auto& L = p.levels.back();
    L.resize(rows, 35);
    L.A = gaussian(rng, rows, 35);
    // The last level is a postural task on 29 joints: a selection of variables.
    if (rows == 29) {
      L.A.setZero();
      for (int i = 0; i < 29; ++i) L.A(i, 6 + i) = 1.0;
    }
    L.b = L.A * x_target;
  }
  p.global.resize(0, 35);
  p.lower_bound = Eigen::VectorXd::Constant(35, -0.6);
  p.upper_bound = Eigen::VectorXd::Constant(35, 0.6);
  p.lower_bound.head(6).setConstant(-kInf);  // floating base
  p.upper_bound.head(6).setConstant(kInf);
  return p;
}

template <class Solver>
void Hierarchy(benchmark::State& state) {
  mot::solvers::Problem p = wholeBodyIk();
  Solver solver(p);
  Eigen::VectorXd x(35);
  solver.solve(p, x);
  std::mt19937 rng(3);
  const Eigen::VectorXd db = gaussian(rng, 12, 1) * 1e-3;
  double sign = 1.0;
  int failures = 0;
  for (auto _ : state) {
    p.levels[0].b += sign * db;
    sign = -sign;
    failures += solver.solve(p, x) != mot::solvers::Status::Optimal;
  }
  int active = 0;
  for (int i = 0; i < 35; ++i) active += std::abs(std::abs(x[i]) - 0.6) < 1e-9;
  state.counters["active_bounds"] = active;
  state.counters["failures"] = failures;
  if constexpr (std::is_same_v<Solver, mot::solvers::Ihqp>) {
    state.counters["iterations"] = solver.iterations();
    int active_rows = 0;
    for (int i = 0; i < 4; ++i) active_rows += solver.levelSolver(i).activeCount();
    state.counters["active_rows_all_levels"] = active_rows;
  }
}

void IhqpWholeBody(benchmark::State& state) { Hierarchy<mot::solvers::Ihqp>(state); }
void EhqpWholeBody(benchmark::State& state) { Hierarchy<mot::solvers::Ehqp>(state); }

void IhqpWholeBodyCold(benchmark::State& state) {
  mot::solvers::Problem p = wholeBodyIk();
  mot::solvers::IhqpOptions options;
  options.qp.warm_start = false;
  mot::solvers::Ihqp solver(p, options);
  Eigen::VectorXd x(35);
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(p, x));
  state.counters["iterations"] = solver.iterations();
}

}  // namespace

BENCHMARK(QpCold)->Arg(35)->Arg(60)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(QpWarm)->Arg(35)->Arg(60)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(IhqpWholeBody)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(IhqpWholeBodyCold)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(EhqpWholeBody)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The robot squat (examples/squat.yaml: the paper's levels plus viability, velocity and acceleration limits,
// the CoM on the legs, the trunk upright, damping 1e-3) on COMAN: one full control cycle (time, model update,
// stack update, solve, after-solve hook) over 12,000 cycles of the squat through the knees' saturation, with
// iHQP and, in the same run, with eHQP on the same stack (eHQP ignores the inequalities: the ratio is what
// the inequalities cost). And one `mot sim` cycle: the same controller plus MuJoCo's step (2 substeps).
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "cycle_stats.h"
#include "mot/io/problem_file.h"
#include "mot/sim/simulator.h"

namespace {

using mot::bench::reportCycles;

const char* kFile = MOT_SOURCE_DIR "/examples/squat.yaml";

// The configurations and applied velocities of the robot squat's kinematic closed loop, recorded once.
struct Trajectory {
  std::vector<Eigen::VectorXd> q, v;
};
const Trajectory& trajectory() {
  static const Trajectory t = [] {
    auto p = mot::io::loadProblem(kFile);
    Trajectory out;
    Eigen::VectorXd q = p.initialConfiguration(), v = Eigen::VectorXd::Zero(p.model().nv());
    for (int k = 0; k < p.run().cycles(); ++k) {
      p.setTime(k * p.run().dt);
      p.model().setJointPosition(q);
      p.update();
      p.autoStack().afterSolve(p.solve(v), v);
      out.q.push_back(q);
      out.v.push_back(v);
      p.model().integrate(q, v, p.run().dt, q);
    }
    return out;
  }();
  return t;
}

void robotCycle(benchmark::State& state, const std::string& solver) {
  const auto& t = trajectory();
  mot::io::LoadOverrides overrides;
  overrides.solver = solver;
  auto p = mot::io::loadProblem(kFile, overrides);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(p.model().nv()), applied = v;
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % t.q.size();
    if (i == 0) p.autoStack().afterSolve(mot::solvers::Status::Optimal, v.setZero());  // the replay restarts at rest
    const auto start = std::chrono::steady_clock::now();
    p.setTime(static_cast<double>(i) * p.run().dt);
    p.model().setJointPosition(t.q[i]);
    p.update();
    const auto status = p.solve(v);
    benchmark::DoNotOptimize(v.data());
    // The hook gets the recorded velocity (the same as iHQP's, to rounding): every solver and repetition
    // then replays the same states and the same memory of the previous cycle.
    applied = t.v[i];
    p.autoStack().afterSolve(status, applied);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  reportCycles(state, us);
}

void BM_RobotSquatCycle_iHQP(benchmark::State& state) { robotCycle(state, "iHQP"); }
void BM_RobotSquatCycle_eHQP(benchmark::State& state) { robotCycle(state, "eHQP"); }
BENCHMARK(BM_RobotSquatCycle_iHQP)->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_RobotSquatCycle_eHQP)->Unit(benchmark::kMicrosecond)->Iterations(12000)->Repetitions(3)->ReportAggregatesOnly(true);

// One mot sim cycle: sense, the controller's cycle, the servo reference, MuJoCo's step (as io/sim_run.cpp,
// without the log). The squat runs 5 s; the loop restarts from the initial state after it.
void BM_SimCycle(benchmark::State& state) {
  auto p = mot::io::loadProblem(kFile);
  auto& m = p.model();
  mot::sim::Options options = p.sim().options;
  options.dt = p.run().dt;
  mot::sim::Simulator sim(p.modelPath(), p.loadOptions(), options, m);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv()), q_ref = p.initialConfiguration();
  std::vector<double> us, sim_us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  sim_us.reserve(static_cast<std::size_t>(state.max_iterations));
  int k = 0;
  for (auto _ : state) {
    if (k % p.run().cycles() == 0) {
      state.PauseTiming();
      sim.reset(p.initialConfiguration());
      q_ref = p.initialConfiguration();
      p.autoStack().afterSolve(mot::solvers::Status::Optimal, v.setZero());
      state.ResumeTiming();
    }
    const auto start = std::chrono::steady_clock::now();
    p.setTime((k % p.run().cycles()) * p.run().dt);
    m.setJointPosition(sim.q());
    m.setJointVelocity(sim.v());
    p.update();
    p.autoStack().afterSolve(p.solve(v), v);
    sim.setReference(q_ref, v);
    const auto step = std::chrono::steady_clock::now();
    sim.step();
    const auto end = std::chrono::steady_clock::now();
    m.integrate(q_ref, v, p.run().dt, q_ref);
    us.push_back(std::chrono::duration<double, std::micro>(end - start).count());
    sim_us.push_back(std::chrono::duration<double, std::micro>(end - step).count());
    ++k;
  }
  std::sort(sim_us.begin(), sim_us.end());
  state.counters["sim_step_median_us"] = sim_us.empty() ? 0.0 : sim_us[sim_us.size() / 2];
  reportCycles(state, us);
}
BENCHMARK(BM_SimCycle)->Unit(benchmark::kMicrosecond)->Iterations(10000)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

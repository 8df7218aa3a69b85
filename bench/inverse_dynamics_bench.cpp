// One inverse-dynamics cycle on COMAN (tests/common/id_problem.h: x = 35 + 12 variables, 3 levels, the
// dynamics, torque limits, cones and CoP global): model update (M, h, Jacobians, J̇v on first query),
// stack update, iHQP solve, torques. Over the states of a torque-controlled squat in MuJoCo (recorded once:
// a 0.2 m CoM drop in 2 s, then held). Compare with BM_SquatCycle_iHQP (the velocity squat) in the same run:
//   mot_bench --benchmark_filter='BM_IdCycle|BM_SquatCycle_iHQP'
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "common/id_problem.h"
#include "common/test_utils.h"
#include "cycle_stats.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"

namespace {

using mot::testing::IdProblem;

struct Sample {
  Eigen::VectorXd q, v;
  Eigen::Vector3d com_ref;
};

Eigen::Vector3d comRef(const Eigen::Vector3d& c0, double t) {
  const double s = std::min(t / 2.0, 1.0);
  return c0 - Eigen::Vector3d(0, 0, 0.2 * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)));
}

const std::vector<Sample>& trajectory() {
  static const std::vector<Sample> samples = [] {
    IdProblem p;
    const mot::sim::Options o = IdProblem::torqueSimOptions();
    mot::sim::Simulator sim(mot::testing::modelPath("coman/coman_floating_base.urdf"), {}, o, *p.model);
    sim.reset(p.model->getJointPosition());
    mot::dynamics::InverseDynamics id(p.model, p.contacts);
    Eigen::Vector3d c0;
    p.model->getCOM(c0);
    p.stack->update();
    mot::solvers::Ihqp solver(p.stack->problem(), IdProblem::solverOptions());
    Eigen::VectorXd x = Eigen::VectorXd::Zero(p.layout.n());
    std::vector<Sample> out;
    for (int k = 0; k < 3000; ++k) {
      const Eigen::Vector3d ref = comRef(c0, k * 1e-3);
      out.push_back({sim.q(), sim.v(), ref});
      p.model->setJointPosition(sim.q());
      p.model->setJointVelocity(sim.v());
      p.model->update();
      p.com->setReference(ref);
      p.stack->update();
      solver.solve(p.stack->problem(), x);
      id.compute(x.head(p.model->nv()), x.tail(12));
      sim.setTorque(id.generalizedForces());
      sim.step();
    }
    return out;
  }();
  return samples;
}

// Sense (the recorded state) and update the model and `stack` (p's own, or another over p's tasks).
void sense(IdProblem& p, const Sample& s, mot::stack::AutoStack& stack) {
  p.model->setJointPosition(s.q);
  p.model->setJointVelocity(s.v);
  p.model->update();
  p.com->setReference(s.com_ref);
  stack.update();
}

// Times `cycle(sample)` alone, cycle by cycle, over the recorded squat.
template <class Cycle>
void timeCycles(benchmark::State& state, Cycle&& cycle) {
  const auto& samples = trajectory();
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(state.max_iterations));
  std::size_t k = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    cycle(samples[k++ % samples.size()]);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  mot::bench::reportCycles(state, us);
}

void BM_IdCycle(benchmark::State& state) {
  IdProblem p;
  p.stack->update();
  mot::solvers::Ihqp solver(p.stack->problem(), IdProblem::solverOptions());
  mot::dynamics::InverseDynamics id(p.model, p.contacts);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.layout.n());
  timeCycles(state, [&](const Sample& s) {
    sense(p, s, *p.stack);
    benchmark::DoNotOptimize(solver.solve(p.stack->problem(), x));
    id.compute(x.head(p.model->nv()), x.tail(12));
    benchmark::DoNotOptimize(id.torques()[0]);
  });
}
BENCHMARK(BM_IdCycle)->Unit(benchmark::kMicrosecond)->Iterations(9000)->Repetitions(3)->ReportAggregatesOnly(true);

// The same cycle without the solve and the torques: what the model and the stack cost.
void BM_IdModelAndStackUpdate(benchmark::State& state) {
  IdProblem p;
  timeCycles(state, [&](const Sample& s) {
    sense(p, s, *p.stack);
    benchmark::DoNotOptimize(p.stack->problem().levels[0].A(0, 0));
  });
}
BENCHMARK(BM_IdModelAndStackUpdate)->Unit(benchmark::kMicrosecond)->Iterations(9000)->Repetitions(3)->ReportAggregatesOnly(true);

// Variant: the dynamics and the contacts as the top level's equalities (iHQP projects them out exactly)
// instead of a global equality constraint that every level's QP carries as active rows. Measured faster,
// but it changes what a conflict does: with the constraints contradicting them the dynamics become a
// least-squares level instead of an Infeasible status.
void BM_IdCycleDynamicsOnTop(benchmark::State& state) {
  IdProblem p;
  const auto& x = p.layout;
  auto reg = std::make_shared<mot::tasks::force::Regularization>(p.contacts, 1e-4);
  auto s = (x(p.dynamics) + x(p.left) + x(p.right)) / x(p.com) / (x(p.posture) + x(reg)) << x(p.torque_limits) << x(p.cop)
           << x(p.cones);
  mot::stack::AutoStack stack(s);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), IdProblem::solverOptions());
  Eigen::VectorXd sol = Eigen::VectorXd::Zero(x.n());
  timeCycles(state, [&](const Sample& smp) {
    sense(p, smp, stack);
    benchmark::DoNotOptimize(solver.solve(stack.problem(), sol));
  });
}
BENCHMARK(BM_IdCycleDynamicsOnTop)->Unit(benchmark::kMicrosecond)->Iterations(9000)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace

// The robot squat's whole cycle (examples/squat.yaml: acceleration limits, viability, the after-solve hook,
// the safe fallback) and the simulator's step allocate nothing once built.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "mot/io/problem_file.h"
#include "mot/sim/simulator.h"

namespace {

TEST(RobotCycleNoAlloc, SquatWithAccelerationLimitsAndFallbacks) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/squat.yaml");
  auto& m = p.model();
  Eigen::VectorXd q = p.initialConfiguration(), v = Eigen::VectorXd::Zero(m.nv());
  const double dt = p.run().dt;
  auto cycle = [&](int k) {
    p.setTime(k * dt);
    m.setJointPosition(q);
    p.update();
    auto status = p.solve(v);
    if (k % 7 == 0) status = mot::solvers::Status::NumericalFailure;  // the fallback path too
    p.autoStack().afterSolve(status, v);
    m.integrate(q, v, dt, q);
  };
  for (int k = 0; k < 10; ++k) cycle(k);
  mot::testing::AllocationCounter counter;
  for (int k = 10; k < 3000; ++k) cycle(k);  // through the knees reaching their limit
  EXPECT_EQ(counter.count(), 0u);
}

TEST(RobotCycleNoAlloc, SimulatorStep) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/squat.yaml");
  auto options = p.sim().options;
  mot::sim::Simulator sim(p.modelPath(), p.loadOptions(), options, p.model());
  sim.reset(p.initialConfiguration());
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(p.model().nv());
  for (int k = 0; k < 10; ++k) {
    sim.setReference(p.initialConfiguration(), v);
    sim.step();
  }
  mot::testing::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) {
    sim.setReference(p.initialConfiguration(), v);
    sim.step();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(sim.contactWrench(0)[2], 0.0);
}

}  // namespace

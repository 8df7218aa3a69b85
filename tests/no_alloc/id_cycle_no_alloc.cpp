// The inverse-dynamics cycle on COMAN (tests/common/id_problem.h: placed acceleration tasks, the dynamics,
// torque limits, cones, CoP; iHQP; the torques; the after-solve hook) and the torque-actuated simulator's
// step allocate nothing once built.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "common/id_problem.h"
#include "common/test_utils.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/velocity_limits.h"
#include "mot/tasks/acceleration/angular_momentum.h"
#include "mot/tasks/acceleration/cartesian.h"

TEST(IdCycleNoAlloc, SenseUpdateSolveTorquesAct) {
  mot::testing::IdProblem p;
  const mot::sim::Options o = mot::testing::IdProblem::torqueSimOptions();
  mot::sim::Simulator sim(mot::testing::modelPath("coman/coman_floating_base.urdf"), {}, o, *p.model);
  sim.reset(p.model->getJointPosition());
  mot::dynamics::InverseDynamics id(p.model, p.contacts);
  p.stack->update();
  mot::solvers::Ihqp solver(p.stack->problem(), mot::testing::IdProblem::solverOptions());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.layout.n());
  const int nv = p.model->nv();
  Eigen::Vector3d c0;
  p.model->getCOM(c0);
  auto cycle = [&](int k) {
    p.model->setJointPosition(sim.q());
    p.model->setJointVelocity(sim.v());
    p.model->update();
    p.com->setReference(c0 - Eigen::Vector3d(0, 0, 0.02 * std::sin(k * 1e-3)));
    p.stack->update();
    const auto status = solver.solve(p.stack->problem(), x);
    // Every 50th cycle treated as failed: the safe fallback (bounds, the last good wrenches) allocates nothing.
    p.stack->afterSolve(k % 50 == 49 ? mot::solvers::Status::IterationLimit : status, x);
    id.compute(x.head(nv), x.tail(12));
    sim.setTorque(id.generalizedForces());
    sim.step();
    return status;
  };
  for (int k = 0; k < 10; ++k) cycle(k);
  int optimal = 0;
  mot::testing::AllocationCounter counter;
  for (int k = 10; k < 1000; ++k) optimal += cycle(k) == mot::solvers::Status::Optimal;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(optimal, 990);
}

TEST(IdCycleNoAlloc, AngularMomentumDifferencesOnItsOwnCopy) {
  mot::testing::IdProblem p;
  mot::tasks::acceleration::AngularMomentum task(p.model);
  Eigen::VectorXd v = Eigen::VectorXd::Constant(p.model->nv(), 0.1);
  p.model->setJointVelocity(v);
  p.model->update();
  task.update();
  mot::testing::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) {
    v[10] = 0.01 * k;
    p.model->setJointVelocity(v);
    p.model->update();
    task.update();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(task.bias().norm(), 0.0);
}

TEST(IdCycleNoAlloc, CartesianAndLimitsUpdate) {
  mot::testing::IdProblem p;
  mot::tasks::acceleration::Cartesian hand(p.model, "LSoftHand", "world", "hand");
  mot::constraints::acceleration::JointLimits limits(p.model, 1e-3, 10.0);
  mot::constraints::acceleration::VelocityLimits speeds(p.model, 1e-3);
  Eigen::VectorXd v = Eigen::VectorXd::Constant(p.model->nv(), 0.1);
  auto all = [&] {
    hand.update();
    limits.update();
    speeds.update();
  };
  all();
  mot::testing::AllocationCounter counter;
  for (int k = 0; k < 50; ++k) {
    v[12] = 0.01 * k;
    p.model->setJointVelocity(v);
    p.model->update();
    all();
  }
  EXPECT_EQ(counter.count(), 0u);
}

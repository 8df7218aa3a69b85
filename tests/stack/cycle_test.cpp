// The control cycle's protocol (mot/stack/auto_stack.h): update() is pure (two updates equal one, and the
// constructor's update does not count as a cycle), every state advance happens once per cycle in the
// after-solve commit, and step() is update → solve → afterSolve. LoadedProblem::step is the same cycle for a
// problem file, and afterSolve refuses an x of the wrong size.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mot/io/problem_file.h"
#include "mot/solvers/ehqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/velocity/cartesian_admittance.h"
#include "mot/tasks/velocity/joint_admittance.h"
#include "tasks/stack_helpers.h"

using mot::solvers::Status;
using mot::stack::AutoStack;
using Eigen::VectorXd;

namespace {

struct PandaAdmittance {
  std::shared_ptr<mot::model::ModelInterface> model = mot::testing::panda();
  std::shared_ptr<mot::tasks::velocity::CartesianAdmittance> task;
  Eigen::Matrix<double, 6, 1> rate;  // C·F: δ's rate under the constant force
  static constexpr double kDt = 1e-3;

  PandaAdmittance() {
    VectorXd q(model->nq());
    model->neutral(q);
    q[model->jointIndexQ("panda_joint4")] = -1.5;
    mot::testing::setState(*model, q);
    task = std::make_shared<mot::tasks::velocity::CartesianAdmittance>(model, "panda_hand", "panda_hand", kDt, "world", "hand");
    Eigen::Matrix<double, 6, 1> C, w = Eigen::Matrix<double, 6, 1>::Zero();
    C << 0.002, 0.001, 0.003, 0.0, 0.0, 0.0;
    task->setCompliance(C);
    task->setCutoffFrequency(std::numeric_limits<double>::infinity());
    const Eigen::Matrix3d R = model->getPose("panda_hand").linear();
    const Eigen::Vector3d F(4.0, -6.0, 2.0);
    w.head<3>() = R.transpose() * F;
    task->setMeasuredWrench(w);
    rate.setZero();
    rate.head<3>() = C.head<3>().cwiseProduct(F);
  }
};

}  // namespace

TEST(Cycle, UpdateIsPureAndTheAdmittanceAdvancesOncePerCycle) {
  PandaAdmittance a;
  AutoStack stack(a.task);  // the constructor updates
  stack.update();
  stack.update();
  // One cycle's displacement, whatever the number of updates before the commit.
  EXPECT_LT((a.task->displacement() - a.kDt * a.rate).norm(), 1e-15);

  mot::solvers::Ehqp solver(stack.problem());
  VectorXd v;
  for (int k = 1; k <= 10; ++k) {
    const auto cycle = stack.step(solver, v);
    ASSERT_EQ(cycle.status, Status::Optimal);
    EXPECT_FALSE(cycle.fallback);
    EXPECT_GE(cycle.solve_us, 0.0);
    EXPECT_LT((a.task->displacement() - k * a.kDt * a.rate).norm(), 1e-15) << "cycle " << k;
  }
  // After the commit, updates again compute the next cycle only.
  stack.update();
  stack.update();
  EXPECT_LT((a.task->displacement() - 11 * a.kDt * a.rate).norm(), 1e-15);
  EXPECT_EQ(v.size(), stack.n());
}

TEST(Cycle, JointAdmittanceUpdatesArePureToo) {
  auto model = mot::testing::panda();
  VectorXd q(model->nq());
  model->neutral(q);
  mot::testing::setState(*model, q);
  auto task = std::make_shared<mot::tasks::velocity::JointAdmittance>(
      model, 1e-3, "arm", mot::tasks::velocity::JointAdmittance::Coordinates::All,
      mot::tasks::velocity::JointAdmittance::Measurement::ExternalTorque);
  VectorXd c = VectorXd::Zero(model->nv()), tau = VectorXd::Zero(model->nv());
  c[1] = 0.05;
  tau[1] = 2.0;
  task->setCompliance(c);
  task->setCutoffFrequency(std::numeric_limits<double>::infinity());
  task->setMeasuredTorque(tau);
  AutoStack stack(task);
  for (int k = 0; k < 3; ++k) stack.update();
  EXPECT_NEAR(task->displacement()[1], 1e-3 * 0.1, 1e-15);
  mot::solvers::Ehqp solver(stack.problem());
  VectorXd v;
  for (int k = 0; k < 4; ++k) stack.step(solver, v);
  EXPECT_NEAR(task->displacement()[1], 4 * 1e-3 * 0.1, 1e-15);
}

TEST(Cycle, AfterSolveRefusesAnXOfTheWrongSize) {
  PandaAdmittance a;
  AutoStack stack(a.task);
  VectorXd wrong = VectorXd::Zero(stack.n() + 1);
  try {
    stack.afterSolve(Status::Optimal, wrong);
    FAIL() << "accepted an x of size n + 1";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("size " + std::to_string(stack.n() + 1)), std::string::npos) << e.what();
  }
  VectorXd empty;  // a first solve that failed: the fallback, sized n
  EXPECT_TRUE(stack.afterSolve(Status::Infeasible, empty));
  EXPECT_EQ(empty.size(), stack.n());
}

namespace {

// 300 cycles of examples/squat.yaml with one of three loops; returns |q − q0|.
enum class Loop { Step, ThreeCalls, WithoutAfterSolve };
double squatDrift(Loop loop) {
  auto p = mot::io::loadProblem(std::string(MOT_SOURCE_DIR) + "/examples/squat.yaml");
  const VectorXd q0 = p.initialConfiguration();
  VectorXd q = q0, v;
  const double dt = p.run().dt;
  for (int k = 0; k < 300; ++k) {
    p.setTime(k * dt);
    p.model().setJointPosition(q);
    if (loop == Loop::Step) {
      p.step(v);
    } else {
      p.update();
      const Status status = p.solve(v);
      if (loop == Loop::ThreeCalls) p.autoStack().afterSolve(status, v);
    }
    p.model().integrate(q, v, dt, q);
  }
  return (q - q0).norm();
}

}  // namespace

TEST(Cycle, LoadedProblemStepIsTheWholeCycle) {
  const double step = squatDrift(Loop::Step), three = squatDrift(Loop::ThreeCalls),
               without = squatDrift(Loop::WithoutAfterSolve);
  std::printf("|q - q0| after 300 cycles: step %.6f, update+solve+afterSolve %.6f, without afterSolve %.6f\n", step,
              three, without);
  EXPECT_EQ(step, three);  // the same calls, bit for bit
  // Without the commit MinimumAcceleration's previous solution and JointLimits' command never advance.
  EXPECT_GT(std::abs(step - without), 1e-3);
}

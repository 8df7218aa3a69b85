// Smooth, safe velocity IK: JointLimits' viability bounds, AccelerationLimits and JerkLimits that yield to the
// limit bounds (never contradictory), and AutoStack::afterSolve's safe fallback on failed cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/test_utils.h"
#include "mot/constraints/velocity/acceleration_limits.h"
#include "mot/constraints/velocity/jerk_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/io/problem_file.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/velocity/minimum_acceleration.h"
#include "mot/tasks/velocity/postural.h"
#include "tasks/stack_helpers.h"

using namespace mot;
namespace cv = mot::constraints::velocity;
using Eigen::VectorXd;

namespace {

using mot::testing::coman;
using mot::testing::panda;
using mot::testing::setState;

// Braking from (q, v) at a per cycle (v − a·dt each cycle) until stopped: the furthest position reached.
double brakeTo(double q, double v, double a, double dt) {
  double x = q + v * dt;
  for (double w = v - std::copysign(a * dt, v); w * v > 0; w -= std::copysign(a * dt, v)) x += w * dt;
  return x;
}

}  // namespace

TEST(MotionLimits, ViabilityBoundsAreTheBrakingFormulaAndConservative) {
  auto model = panda();
  const double dt = 0.001, a = 20.0;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    cv::JointLimits jl(model, dt);
    jl.setAccelerationLimits(a);
    jl.update();
    for (int i = 0; i < model->nv(); ++i) {
      const double to_max = model->qMax()[i] - q[i], to_min = q[i] - model->qMin()[i];
      const double ad = a * dt;
      EXPECT_NEAR(jl.upperBound()[i], std::min(to_max / dt, -ad + std::sqrt(ad * ad + 2 * a * to_max)), 1e-9);
      EXPECT_NEAR(jl.lowerBound()[i], std::max(-to_min / dt, ad - std::sqrt(ad * ad + 2 * a * to_min)), 1e-9);
      // Braking from the bound at a per cycle never passes the limit (the bound is conservative).
      EXPECT_LE(brakeTo(q[i], jl.upperBound()[i], a, dt), model->qMax()[i] + 1e-12);
      EXPECT_GE(brakeTo(q[i], jl.lowerBound()[i], a, dt), model->qMin()[i] - 1e-12);
    }
  }
}

TEST(MotionLimits, PastALimitThePushBackIsGentle) {
  auto model = panda();
  VectorXd q = 0.5 * (model->qMin() + model->qMax());
  const int j = 3;
  q[j] = model->qMax()[j] + 0.005;  // 5 mrad past (a measured state)
  setState(*model, q);
  cv::JointLimits plain(model, 0.001), viable(model, 0.001);
  viable.setAccelerationLimits(20.0);
  plain.update();
  viable.update();
  EXPECT_NEAR(plain.upperBound()[j], -5.0, 1e-9);   // back within one cycle: a 5 rad/s kick
  EXPECT_NEAR(viable.upperBound()[j], -0.02, 1e-12);  // back at a·dt: 0.02 rad/s
  EXPECT_LT(viable.lowerBound()[j], viable.upperBound()[j]);
}

TEST(MotionLimits, BadInputIsNamed) {
  auto model = panda();
  cv::JointLimits jl(model, 0.01);
  EXPECT_THROW(jl.setAccelerationLimits(0.0), std::invalid_argument);
  EXPECT_THROW(jl.setAccelerationLimits(VectorXd::Constant(3, 1.0)), std::invalid_argument);
  auto limits = std::make_shared<cv::JointLimits>(model, 0.01);
  EXPECT_THROW(cv::AccelerationLimits(model, 0.0, 10.0), std::invalid_argument);
  EXPECT_THROW(cv::AccelerationLimits(model, 0.01, -1.0), std::invalid_argument);
  auto other = coman();
  auto foreign = std::make_shared<cv::JointLimits>(other, 0.01);
  try {
    cv::AccelerationLimits bad(model, 0.01, 10.0, {foreign});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint_limits"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected nv"), std::string::npos) << e.what();
  }
  cv::AccelerationLimits acc(model, 0.01, 10.0, {limits});
  EXPECT_THROW(acc.setPreviousSolution(VectorXd::Constant(model->nv(), std::nan(""))), std::invalid_argument);
  EXPECT_THROW(cv::JerkLimits(model, 0.01, 0.0), std::invalid_argument);
}

TEST(MotionLimits, AccelerationAndJerkBoxesYieldToTheLimits) {
  auto model = panda();
  const double dt = 0.01;
  VectorXd q = 0.5 * (model->qMin() + model->qMax());
  setState(*model, q);
  auto vl = std::make_shared<cv::VelocityLimits>(model);
  auto acc = std::make_shared<cv::AccelerationLimits>(model, dt, 10.0, std::vector<constraints::Constraint::Ptr>{vl});
  VectorXd prev = VectorXd::Zero(model->nv());
  prev[0] = 0.5;
  prev[1] = model->vMax()[1] + 1.0;  // beyond the velocity limit: the box cannot meet it
  acc->afterSolve(prev);
  acc->update();
  EXPECT_NEAR(acc->lowerBound()[0], 0.4, 1e-12);
  EXPECT_NEAR(acc->upperBound()[0], 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(acc->lowerBound()[1], model->vMax()[1]);  // the velocity limit wins
  EXPECT_DOUBLE_EQ(acc->upperBound()[1], model->vMax()[1]);
  EXPECT_EQ(acc->exceeded(), 1);
  for (int i = 0; i < model->nv(); ++i) {
    EXPECT_LE(acc->lowerBound()[i], acc->upperBound()[i]);
    EXPECT_GE(acc->lowerBound()[i], vl->lowerBound()[i]);
    EXPECT_LE(acc->upperBound()[i], vl->upperBound()[i]);
  }
  // Jerk: the box around 2 v1 − v2, half-width j·dt².
  cv::JerkLimits jerk(model, dt, 100.0, {acc});
  VectorXd v2 = VectorXd::Zero(model->nv()), v1 = VectorXd::Zero(model->nv());
  v1[0] = 0.45;
  v2[0] = 0.4;
  jerk.afterSolve(v2);
  jerk.afterSolve(v1);
  jerk.update();  // updates acc first (its child): acc's box is around 0.5
  EXPECT_NEAR(jerk.lowerBound()[0], 0.5 - 0.01, 1e-12);
  EXPECT_NEAR(jerk.upperBound()[0], 0.5 + 0.01, 1e-12);
}

// An integrated closed loop with random task references jumping every 50 cycles, the three limits at one
// a_max: the bounds never contradict each other, the acceleration box never has to yield, and every cycle
// keeps |Δv| ≤ a_max·dt and the joints inside their limits.
TEST(MotionLimits, ViabilityAndAccelerationNeverContradictAlongAnIntegratedLoop) {
  for (const char* robot : {"panda", "coman"}) {
    auto model = std::string(robot) == "coman" ? coman() : panda();
    const double dt = 0.005, a = 15.0;
    std::mt19937 rng(5);
    VectorXd q(model->nq());
    model->neutral(q);
    for (int i = model->isFloatingBase() ? 7 : 0; i < model->nq(); ++i) {
      const double margin = std::min(0.05, 0.25 * (model->qMax()[i] - model->qMin()[i]));
      q[i] = std::clamp(q[i], model->qMin()[i] + margin, model->qMax()[i] - margin);
    }
    setState(*model, q);
    auto jl = std::make_shared<cv::JointLimits>(model, dt);
    jl->setAccelerationLimits(a);
    auto vl = std::make_shared<cv::VelocityLimits>(model);
    auto acc = std::make_shared<cv::AccelerationLimits>(model, dt, a, std::vector<constraints::Constraint::Ptr>{jl, vl});
    auto posture = std::make_shared<tasks::velocity::Postural>(model);
    posture->setLambda(20.0);
    stack::AutoStack stack(tasks::Task::Ptr(posture) << jl << vl << acc);
    solvers::Ihqp solver(stack.problem());
    VectorXd v = VectorXd::Zero(model->nv()), prev = v;
    int failures = 0, yields = 0;
    double worst_dv = 0, worst_violation = 0;
    const int first = model->isFloatingBase() ? 6 : 0, offset = model->nq() - model->nv();
    for (int k = 0; k < 2000; ++k) {
      if (k % 50 == 0) {  // a new target, often beyond the limits: the joints brake into them
        VectorXd target = mot::testing::randomConfiguration(*model, rng);
        for (int i = model->isFloatingBase() ? 7 : 0; i < model->nq(); ++i) target[i] *= 1.5;
        posture->setReference(target);
      }
      model->setJointPosition(q);
      model->update();
      stack.update();
      yields += acc->exceeded();
      const auto status = solver.solve(stack.problem(), v);
      failures += status != solvers::Status::Optimal;
      stack.afterSolve(status, v);
      for (int i = first; i < model->nv(); ++i) worst_dv = std::max(worst_dv, std::abs(v[i] - prev[i]));
      prev = v;
      model->integrate(q, v, dt, q);
      for (int i = first; i < model->nv(); ++i)
        worst_violation = std::max({worst_violation, q[i + offset] - model->qMax()[i + offset], model->qMin()[i + offset] - q[i + offset]});
    }
    EXPECT_EQ(failures, 0) << robot;
    EXPECT_EQ(yields, 0) << robot;
    EXPECT_LE(worst_dv, a * dt + 1e-9) << robot;
    EXPECT_LE(worst_violation, 1e-9) << robot;
  }
}

// The safe fallback: failures injected on 30 % of the robot squat's cycles (examples/squat.yaml, the loop of
// mot run). On a failed cycle no joint speeds up or reverses (it brakes toward zero by at most a_max·dt), no
// joint ever leaves its limits, and every cycle keeps |Δv| ≤ a_max·dt.
TEST(MotionLimits, InjectedFailuresBrakeSafelyInTheRobotSquat) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/squat.yaml");
  auto& m = p.model();
  const double dt = p.run().dt, a = 20.0;
  std::mt19937 rng(1);
  std::bernoulli_distribution fail(0.3);
  VectorXd q = p.initialConfiguration(), v = VectorXd::Zero(m.nv()), prev = v;
  int injected = 0, fallbacks = 0;
  double worst_dv = 0, worst_violation = 0, worst_speedup = 0;
  for (int k = 0; k < p.run().cycles(); ++k) {
    p.setTime(k * dt);
    m.setJointPosition(q);
    p.update();
    auto status = p.solve(v);
    const bool inject = fail(rng);
    if (inject) {
      status = solvers::Status::NumericalFailure;  // as if the solver had failed: v holds a stale solution
      ++injected;
    }
    fallbacks += p.autoStack().afterSolve(status, v);
    for (int i = 6; i < m.nv(); ++i) {
      worst_dv = std::max(worst_dv, std::abs(v[i] - prev[i]));
      if (inject) {
        worst_speedup = std::max(worst_speedup, std::abs(v[i]) - std::abs(prev[i]));
        if (std::abs(v[i]) > 1e-9 && std::abs(prev[i]) > 1e-9) {  // a rounding-level sign is no reversal
          EXPECT_GE(v[i] * prev[i], 0.0) << "joint " << m.jointNameOfV(i) << " reversed on a failed cycle " << k;
        }
      }
    }
    prev = v;
    m.integrate(q, v, dt, q);
    for (int i = 7; i < m.nq(); ++i)
      worst_violation = std::max({worst_violation, q[i] - m.qMax()[i], m.qMin()[i] - q[i]});
  }
  EXPECT_EQ(fallbacks, injected);
  EXPECT_GT(injected, 1000);
  EXPECT_LE(worst_speedup, 1e-12);
  EXPECT_LE(worst_dv, a * dt + 1e-9);
  EXPECT_LE(worst_violation, 1e-9);
}

TEST(MotionLimits, FallbackWithoutAccelerationLimitsStopsInsideTheLimits) {
  auto model = panda();
  VectorXd q = 0.5 * (model->qMin() + model->qMax());
  q[3] = model->qMax()[3] + 0.01;  // past a limit: the fallback must move it back in, not hold it out
  setState(*model, q);
  auto jl = std::make_shared<cv::JointLimits>(model, 0.01);
  auto posture = std::make_shared<tasks::velocity::Postural>(model);
  stack::AutoStack stack(tasks::Task::Ptr(posture) << jl);
  VectorXd x;  // no solution yet (a first solve that failed)
  EXPECT_TRUE(stack.afterSolve(solvers::Status::Infeasible, x));
  ASSERT_EQ(x.size(), model->nv());
  for (int i = 0; i < model->nv(); ++i) {
    if (i == 3)
      EXPECT_NEAR(x[i], -1.0, 1e-12);  // the push-back bound (γ = 1): −0.01/0.01
    else
      EXPECT_EQ(x[i], 0.0);
  }
}

TEST(MotionLimits, AfterSolveFeedsMinimumAccelerationAndTheBoxes) {
  auto model = panda();
  setState(*model, 0.5 * (model->qMin() + model->qMax()));
  auto smooth = std::make_shared<tasks::velocity::MinimumAcceleration>(model);
  auto acc = std::make_shared<cv::AccelerationLimits>(model, 0.01, 10.0);
  stack::AutoStack stack(tasks::Task::Ptr(smooth) << acc);
  VectorXd x = VectorXd::LinSpaced(model->nv(), -0.3, 0.3);
  EXPECT_FALSE(stack.afterSolve(solvers::Status::Optimal, x));
  EXPECT_TRUE(smooth->previousSolution().isApprox(x));
  EXPECT_TRUE(acc->previousSolution().isApprox(x));
  stack.update();
  EXPECT_TRUE(smooth->b().isApprox(x));
  EXPECT_NEAR(acc->upperBound()[0], x[0] + 0.1, 1e-12);
}

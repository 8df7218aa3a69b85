// acceleration::JointLimits and VelocityLimits on their own discrete dynamics (q⁺ = q + v dt + ½u dt²,
// v⁺ = v + u dt): driven at the worst bound every cycle, a joint never passes its limit, never brakes
// harder than a_max once viable, and comes to rest at the limit; a state past the limit recovers gently.
#include <gtest/gtest.h>

#include <random>

#include "common/test_utils.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/velocity_limits.h"

using Eigen::VectorXd;
using mot::constraints::acceleration::JointLimits;
using mot::constraints::acceleration::VelocityLimits;

TEST(AccelerationJointLimits, DrivenAtTheBoundTheJointStopsAtItsLimit) {
  auto model = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  const double dt = 1e-3, a_max = 10.0;
  JointLimits limits(model, dt, a_max);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    VectorXd q = 0.5 * (model->qMin() + model->qMax()), v = VectorXd::Zero(model->nv());
    const int j = trial % 7;
    q[j] = model->qMin()[j] + u01(rng) * (model->qMax()[j] - model->qMin()[j]);
    const bool up = trial % 2 == 0;
    double worst = 0, hardest = 0, worst_euler = 0;
    int alternations = 0;
    double v_prev = 0, v_prev2 = 0;
    for (int k = 0; k < 4000; ++k) {
      model->setJointPosition(q);
      model->setJointVelocity(v);
      model->update();
      limits.update();
      const double u = up ? limits.upperBound()[j] : limits.lowerBound()[j];
      ASSERT_LE(limits.lowerBound()[j], limits.upperBound()[j]);
      hardest = std::max(hardest, up ? -u : u);
      const double q_euler = q[j] + (v[j] + u * dt) * dt;  // where a semi-implicit Euler step would put it
      worst_euler = std::max(worst_euler, up ? q_euler - model->qMax()[j] : model->qMin()[j] - q_euler);
      q[j] += v[j] * dt + 0.5 * u * dt * dt;
      v[j] += u * dt;
      worst = std::max(worst, up ? q[j] - model->qMax()[j] : model->qMin()[j] - q[j]);
      // Two-cycle sign alternations of v with real jumps once arrived (the arrival itself rings down in a
      // few cycles): a joint bouncing on its limit.
      if (k >= 2000 && v[j] * v_prev < 0 && v_prev * v_prev2 < 0 && std::abs(v[j] - v_prev) > 1e-9) ++alternations;
      v_prev2 = v_prev;
      v_prev = v[j];
    }
    EXPECT_LE(worst, 1e-12) << "joint " << j;
    EXPECT_LE(worst_euler, 1e-12) << "joint " << j;
    EXPECT_EQ(alternations, 0) << "joint " << j;
    EXPECT_LE(hardest, a_max + 1e-9) << "joint " << j;
    EXPECT_NEAR(q[j], up ? model->qMax()[j] : model->qMin()[j], 1e-3) << "joint " << j;
    EXPECT_LT(std::abs(v[j]), 1e-9) << "joint " << j;  // at rest there, not bouncing
  }
}

TEST(AccelerationJointLimits, PastTheLimitTheJointIsBroughtBackAtMostAtAmax) {
  auto model = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  const double dt = 1e-3;
  JointLimits limits(model, dt, 10.0);
  VelocityLimits speeds(model, dt);
  VectorXd q = 0.5 * (model->qMin() + model->qMax()), v = VectorXd::Zero(model->nv());
  const int j = model->jointIndexQ("panda_joint4");
  q[j] = model->qMax()[j] + 0.01;  // measured 10 mrad past, at rest
  model->setJointPosition(q);
  model->setJointVelocity(v);
  model->update();
  limits.update();
  EXPECT_DOUBLE_EQ(limits.upperBound()[j], -10.0);  // pushed back at a_max, no kick
  v[j] = -0.05;                                      // already returning faster than a_max·dt
  model->setJointVelocity(v);
  model->update();
  limits.update();
  speeds.update();
  EXPECT_DOUBLE_EQ(limits.upperBound()[j], 0.0);  // may not accelerate outward, need not push harder
  EXPECT_NEAR(speeds.upperBound()[j], (model->vMax()[j] + 0.05) / dt, 1e-9);
  mot::testing::expectInvalidArgument([&] { JointLimits(model, 1e-3, -1.0); }, "a_max of 'panda_joint1'");
  mot::testing::expectInvalidArgument([&] { VelocityLimits(model, 1e-3, 2.0); }, "scale");
}

TEST(AccelerationJointLimits, CustomLimitsAreTheOnesEnforced) {
  // Limits inside the URDF's (a margin): driven at its bound, the joint stops at the custom limit.
  auto model = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  const double dt = 1e-3, a_max = 10.0, margin = 0.01;  // (the fingers' range is 4 cm)
  JointLimits limits(model, dt, a_max);
  limits.setLimits(model->qMin().array() + margin, model->qMax().array() - margin);
  VectorXd q = 0.5 * (model->qMin() + model->qMax()), v = VectorXd::Zero(model->nv());
  const int j = 3;
  for (int k = 0; k < 4000; ++k) {
    model->setJointPosition(q);
    model->setJointVelocity(v);
    model->update();
    limits.update();
    const double u = limits.upperBound()[j];
    q[j] += v[j] * dt + 0.5 * u * dt * dt;
    v[j] += u * dt;
    ASSERT_LE(q[j], model->qMax()[j] - margin + 1e-12) << "cycle " << k;
  }
  EXPECT_NEAR(q[j], model->qMax()[j] - margin, 1e-6);
  EXPECT_EQ(limits.upperLimits()[j], model->qMax()[j] - margin);
  // Wrong size, NaN, or crossed limits are refused by name.
  mot::testing::expectInvalidArgument([&] { limits.setLimits(VectorXd::Zero(3), VectorXd::Zero(3)); }, "size nq");
  VectorXd lo = model->qMin(), hi = model->qMax();
  lo[2] = std::nan("");
  mot::testing::expectInvalidArgument([&] { limits.setLimits(lo, hi); }, "ordered and not NaN");
  lo = model->qMin();
  lo[4] = hi[4] + 1.0;
  mot::testing::expectInvalidArgument([&] { limits.setLimits(lo, hi); }, "panda_joint5");
}

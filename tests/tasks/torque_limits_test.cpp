// TorqueLimits (velocity level), one update at a time: its rows are the one-period inverse dynamics
// τ(v) = M (v − v_prev)/dt + h − Σ Jᵀ w computed here from the model's parts, the solver's v keeps every
// |τ| within the limits, the external wrenches enter with the sign of a wrench on the robot, and bad input
// is named. Closed loop: tests/sim/torque_limits_test.cpp.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "common/test_utils.h"
#include "tasks/stack_helpers.h"
#include "mot/constraints/velocity/torque_limits.h"
#include "mot/model/mujoco/mujoco_model.h"

using namespace mot;
using mot::constraints::velocity::TorqueLimits;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

using mot::testing::expectInvalidArgument;

}  // namespace

TEST(TorqueLimits, RowsAreTheOnePeriodInverseDynamics) {
  auto model = mot::testing::panda();
  std::mt19937 rng(5);
  const int nv = model->nv();
  const double dt = 1e-3;
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    const VectorXd v_m = VectorXd::Random(nv), v_prev = VectorXd::Random(nv), v = VectorXd::Random(nv);
    model->setJointPosition(q);
    model->setJointVelocity(v_m);
    model->update();
    TorqueLimits k(model, dt, 0.5);
    k.setPreviousSolution(v_prev);
    k.update();
    MatrixXd M(nv, nv);
    VectorXd h(nv);
    model->getInertiaMatrix(M);
    model->getNonlinearTerms(h);
    const VectorXd tau = M * (v - v_prev) / dt + h + model->jointDamping().cwiseProduct(v);  // Panda's URDF damping
    VectorXd got(nv);
    k.torque(v, got);
    EXPECT_LT((got - tau).norm(), 1e-9 * tau.norm());
    // The rows: lA ≤ A v ≤ uA  ⇔  −τ_max ≤ τ(v) ≤ τ_max.
    const VectorXd Av = k.A() * v;
    EXPECT_LT(((Av - k.lowerA()) - (tau + 0.5 * model->effortMax())).norm(), 1e-9 * tau.norm());
    EXPECT_LT(((k.upperA() - Av) - (0.5 * model->effortMax() - tau)).norm(), 1e-9 * tau.norm());
    EXPECT_NEAR(k.load(v), (tau.array().abs() / (0.5 * model->effortMax().array())).maxCoeff(), 1e-12);
  }
}

TEST(TorqueLimits, TheQpSolutionKeepsTheTorquesWithinTheLimits) {
  // A task asking for a large acceleration of every joint, under torque limits well below the URDF's:
  // the reference QP (ALGLIB) finds a v whose τ(v) is at the limits, not beyond.
  auto model = mot::testing::panda();
  VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("panda_joint4")] = -1.5;
  mot::testing::setState(*model, q);
  const int nv = model->nv();
  auto k = std::make_shared<TorqueLimits>(model, 1e-3, 0.3);
  k->update();
  solvers::Problem p;
  p.n = nv;
  solvers::Level level;
  level.resize(nv, nv);
  level.b = VectorXd::Constant(nv, 0.5);  // 0.5 rad/s in one millisecond: 500 rad/s²
  level.A.setIdentity();
  level.constraints.C = k->A();
  level.constraints.lower = k->lowerA();
  level.constraints.upper = k->upperA();
  p.levels.push_back(level);
  p.global.resize(0, nv);
  const VectorXd v = mot::testing::solveLevel(p, 0);
  VectorXd tau(nv);
  k->torque(v, tau);
  const VectorXd limit = 0.3 * model->effortMax();
  for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(tau[i]), limit[i] * (1 + 1e-6)) << model->jointNameOfV(i);
  EXPECT_NEAR(k->load(v), 1.0, 1e-6);  // some joint is at its limit
}

TEST(TorqueLimits, ExternalWrenchesAreWrenchesOnTheRobot) {
  // Fixed-base Panda held still: a force F pushing down on the hand must be resisted by −Jᵀ F more torque.
  auto model = mot::testing::panda();
  VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("panda_joint2")] = 0.5;
  q[model->jointIndexQ("panda_joint4")] = -1.5;
  mot::testing::setState(*model, q);
  const int nv = model->nv();
  TorqueLimits k(model, 1e-3, 1.0, {"panda_hand"});
  model::Vector6d w;
  w << 0, 0, -20, 0, 0, 0;
  k.setExternalWrench(0, w);
  k.update();
  VectorXd tau(nv), g(nv);
  k.torque(VectorXd::Zero(nv), tau);
  model->getGravity(g);
  MatrixXd J(6, nv);
  model->getJacobian(model->linkId("panda_hand"), J);
  EXPECT_LT((tau - (g - J.transpose() * w)).norm(), 1e-9);
}

TEST(TorqueLimits, FloatingBaseConstrainsTheJointsOnly) {
  auto model = mot::testing::coman();
  VectorXd q(model->nq());
  model->neutral(q);
  mot::testing::setState(*model, q);
  TorqueLimits k(model, 1e-3, 1.0, {"l_sole", "r_sole"});
  EXPECT_EQ(k.rows(), model->nv() - 6);
  // Feet carrying the weight: the legs' torques are then those of a standing robot.
  model::Vector6d w = model::Vector6d::Zero();
  w[2] = 0.5 * model->getMass() * 9.81;
  k.setExternalWrench(0, w);
  k.setExternalWrench(1, w);
  k.update();
  VectorXd tau(model->nv());
  k.torque(VectorXd::Zero(model->nv()), tau);
  EXPECT_EQ(tau.head(6).norm(), 0.0);
  EXPECT_TRUE(tau.allFinite());
}

TEST(TorqueLimits, BadInputIsNamed) {
  auto panda = mot::testing::panda();
  expectInvalidArgument([&] { TorqueLimits(panda, 0.0); }, "dt");
  expectInvalidArgument([&] { TorqueLimits(panda, 1e-3, -1.0); }, "scale");
  expectInvalidArgument([&] { TorqueLimits(panda, 1e-3, 1.0, {"panda_hnd"}); }, "panda_hand");
  TorqueLimits k(panda, 1e-3);
  expectInvalidArgument([&] { k.setLimits(VectorXd::Ones(3)); }, "size nv");
  VectorXd bad = VectorXd::Ones(panda->nv());
  bad[2] = 0.0;
  expectInvalidArgument([&] { k.setLimits(bad); }, "panda_joint3");
  expectInvalidArgument([&] { k.setExternalWrench(0, model::Vector6d::Zero()); }, "no wrench link");
  // A model without effort limits: named, unless the limits are given.
  const std::string mjcf = R"(<mujoco><worldbody><body name="a"><joint name="j" type="hinge"/>
      <geom type="sphere" size="0.1" mass="1"/></body></worldbody></mujoco>)";
  auto bare = model::mujoco::MujocoModel::fromMjcfString(mjcf);
  expectInvalidArgument([&] { TorqueLimits(bare, 1e-3); }, "'j' has no effort limit");
  TorqueLimits given(bare, 1e-3, 1.0, {}, "torque_limits", false);
  given.setLimits(VectorXd::Constant(1, 2.0));
  EXPECT_EQ(given.limits()[0], 2.0);
}

// CartesianAdmittance and JointAdmittance, open loop: the Jacobian against finite differences, the
// admittance's discrete law against its closed form (constant wrench: δ grows at C·F; with a stiffness it
// tends to F/K), the wrench moved from the sensor to the task's point, the filter's step response, and
// every bad input named. Closed loop in MuJoCo: tests/sim/admittance_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/finite_difference.h"
#include "common/test_utils.h"
#include "tasks/stack_helpers.h"
#include "mot/tasks/velocity/cartesian_admittance.h"
#include "mot/tasks/velocity/joint_admittance.h"

using namespace mot;
using mot::tasks::velocity::CartesianAdmittance;
using mot::tasks::velocity::JointAdmittance;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Vector6d = model::Vector6d;

namespace {

using mot::testing::coman;
using mot::testing::panda;
using mot::testing::expectInvalidArgument;
using mot::testing::setState;


// One control cycle of a task alone: its update, then the after-solve commit AutoStack::step ends a cycle with.
void cycle(mot::tasks::Task& task) {
  task.update();
  task.afterSolve(VectorXd::Zero(task.n()));
}

Vector6d vec6(double a, double b, double c, double d, double e, double f) {
  Vector6d v;
  v << a, b, c, d, e, f;
  return v;
}

}  // namespace

TEST(Admittance, ModelListsTheSrdfForceTorqueSensors) {
  auto m = coman();
  const std::vector<std::string> expected = {"l_leg_ft", "r_leg_ft", "l_arm_ft", "r_arm_ft"};
  EXPECT_EQ(m->forceTorqueSensors(), expected);
  EXPECT_TRUE(panda()->forceTorqueSensors().empty());  // no SRDF group: any link may be a sensor
}

TEST(Admittance, CartesianJacobianMatchesFiniteDifferences) {
  auto model = coman();
  std::mt19937 rng(11);
  const int link = model->linkId("l_wrist");
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    CartesianAdmittance task(model, "l_wrist", "l_arm_ft", 1e-3, "world", "hand");
    task.setCompliance(Vector6d::Constant(0.01));
    task.setMeasuredWrench(vec6(3, -2, 5, 0.1, 0.2, -0.3));
    task.update();
    const MatrixXd J = mot::testing::finiteDifferencePose(*model, q, [&](const model::ModelInterface& m) {
      Eigen::Isometry3d T;
      m.getPose(link, T);
      return T;
    });
    EXPECT_LT((task.A() - J).cwiseAbs().maxCoeff(), 1e-6) << "trial " << trial;
  }
}

TEST(Admittance, ConstantForceMovesTheReferenceAtComplianceTimesForce) {
  auto model = panda();
  VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("panda_joint4")] = -1.5;
  setState(*model, q);
  const double dt = 1e-3;
  CartesianAdmittance task(model, "panda_hand", "panda_hand", dt, "world", "hand");
  const Vector6d C = vec6(0.002, 0.001, 0.003, 0.05, 0.0, 0.0);
  task.setCompliance(C);
  task.setCutoffFrequency(kInf);  // no filter: the law alone
  task.setLambda(0.0);            // b is then exactly the feed-forward δ̇
  // A world force F, read in the sensor's (the hand's) frame.
  const Eigen::Isometry3d T = model->getPose("panda_hand");
  const Eigen::Vector3d F(4.0, -6.0, 2.0), tau(0.5, 0.0, 0.0);
  Vector6d w;
  w << T.linear().transpose() * F, T.linear().transpose() * tau;
  task.setMeasuredWrench(w);
  for (int k = 0; k < 100; ++k) cycle(task);
  Vector6d expected;
  expected << F, tau;
  expected = C.cwiseProduct(expected);
  EXPECT_LT((task.taskWrench().head<3>() - F).norm(), 1e-12);
  EXPECT_LT((task.b() - expected).norm(), 1e-12);  // the rate C·F, per axis
  EXPECT_LT((task.displacement() - 100 * dt * expected).norm(), 1e-12);
  EXPECT_LT((task.commandedReference().translation() - T.translation() - 100 * dt * expected.head<3>()).norm(), 1e-12);
  // The reference stays where it went once the force is gone (no stiffness).
  task.setMeasuredWrench(Vector6d::Zero());
  cycle(task);
  EXPECT_LT(task.b().norm(), 1e-12);
  EXPECT_LT((task.displacement() - 100 * dt * expected).norm(), 1e-12);
}

TEST(Admittance, StiffnessSettlesAtForceOverStiffnessAndReturns) {
  auto model = panda();
  VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("panda_joint4")] = -1.5;
  setState(*model, q);
  const double dt = 1e-3;
  CartesianAdmittance task(model, "panda_hand", "panda_hand", dt, "world", "hand");
  task.setCompliance(Vector6d::Constant(0.01));
  task.setStiffness(vec6(500, 250, 1000, 10, 10, 10));
  task.setCutoffFrequency(kInf);
  const Eigen::Isometry3d T = model->getPose("panda_hand");
  Vector6d w = Vector6d::Zero();
  w.head<3>() = T.linear().transpose() * Eigen::Vector3d(10, 10, -10);
  task.setMeasuredWrench(w);
  // Implicit Euler: δ_k = F/K (1 − (1 + dt C K)^−k), per axis.
  for (int k = 1; k <= 3000; ++k) {
    cycle(task);
    if (k == 100) {
      const double a = 1.0 / (1.0 + dt * 0.01 * 500);
      EXPECT_NEAR(task.displacement()[0], 10.0 / 500 * (1 - std::pow(a, 100)), 1e-12);
    }
  }
  EXPECT_NEAR(task.displacement()[0], 10.0 / 500, 1e-6);
  EXPECT_NEAR(task.displacement()[1], 10.0 / 250, 1e-4);
  EXPECT_NEAR(task.displacement()[2], -10.0 / 1000, 1e-6);
  task.setMeasuredWrench(Vector6d::Zero());
  for (int k = 0; k < 5000; ++k) cycle(task);
  EXPECT_LT(task.displacement().norm(), 1e-6);  // back at the anchor
}

TEST(Admittance, WrenchMovedFromTheSensorToTheTaskPointAndFiltered) {
  auto model = coman();
  std::mt19937 rng(3);
  const VectorXd q = mot::testing::randomConfiguration(*model, rng);
  setState(*model, q);
  const double dt = 1e-3;
  CartesianAdmittance task(model, "l_wrist", "l_arm_ft", dt, "DWYTorso", "hand");
  task.setCompliance(Vector6d::Constant(1e-3));
  task.setCutoffFrequency(5.0);
  const Vector6d w = vec6(1, 2, 3, 0.4, -0.5, 0.6);  // sensor frame, at its origin
  task.setMeasuredWrench(w);
  const int n = 50;
  for (int k = 0; k < n; ++k) cycle(task);
  // Independently: world force and moment about the wrist, then the torso's axes; the filter's step response.
  const Eigen::Isometry3d S = model->getPose("l_arm_ft"), P = model->getPose("l_wrist"), B = model->getPose("DWYTorso");
  const Eigen::Vector3d f = S.linear() * w.head<3>();
  const Eigen::Vector3d m = S.linear() * w.tail<3>() + (S.translation() - P.translation()).cross(f);
  const double gain = 1.0 - std::pow(std::exp(-2 * M_PI * 5.0 * dt), n);
  Vector6d expected;
  expected << B.linear().transpose() * f, B.linear().transpose() * m;
  EXPECT_LT((task.taskWrench() - gain * expected).norm(), 1e-12 * expected.norm());
  EXPECT_GT(gain, 0.7);
  EXPECT_LT(gain, 0.9);
}

TEST(Admittance, BodyFrameCompliesAlongTheLinkAxes) {
  auto model = panda();
  VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("panda_joint4")] = -1.5;
  q[model->jointIndexQ("panda_joint7")] = 0.7;
  setState(*model, q);
  CartesianAdmittance task(model, "panda_hand", "panda_hand", 1e-3, "world", "hand");
  task.setBodyFrame(true);
  task.setCompliance(vec6(0, 0, 0.01, 0, 0, 0));  // along the hand's own z only
  task.setCutoffFrequency(kInf);
  task.setLambda(0.0);
  task.setMeasuredWrench(vec6(5, 5, 5, 0, 0, 0));  // hand frame
  cycle(task);
  const Eigen::Matrix3d R = model->getPose("panda_hand").linear();
  EXPECT_LT((task.displacement().head<3>() - 1e-3 * 0.05 * R.col(2)).norm(), 1e-14);  // world: along z_hand
  EXPECT_LT((task.b().head<3>() - Eigen::Vector3d(0, 0, 0.05)).norm(), 1e-12);       // the rows: link axes
  EXPECT_LT((task.taskWrench().head<3>() - Eigen::Vector3d(5, 5, 5)).norm(), 1e-12);
}

TEST(Admittance, JointAdmittanceYieldsToTheExternalTorque) {
  auto model = panda();
  VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("panda_joint4")] = -1.5;
  setState(*model, q);
  const int nv = model->nv();
  const double dt = 1e-3;
  JointAdmittance task(model, dt, "arm");
  VectorXd c = VectorXd::Zero(nv), k = VectorXd::Zero(nv);
  c[1] = 0.05;
  c[3] = 0.02;
  k[3] = 400.0;  // time constant 1/(c k) = 0.125 s
  task.setCompliance(c);
  task.setStiffness(k);
  task.setCutoffFrequency(kInf);
  task.setLambda(0.0);
  VectorXd h(nv);
  model->getNonlinearTerms(h);
  // Sensors that read exactly h: the robot holds itself, no external torque, no motion.
  task.setMeasuredTorque(h);
  cycle(task);
  EXPECT_LT(task.b().norm(), 1e-12);
  // An external torque τ_e: the sensors read h − τ_e.
  VectorXd tau_e = VectorXd::Zero(nv);
  tau_e[1] = 2.0;
  tau_e[3] = -4.0;
  tau_e[5] = 3.0;  // no compliance there: no motion
  task.setMeasuredTorque(h - tau_e);
  cycle(task);
  EXPECT_NEAR(task.b()[1], 0.05 * 2.0, 1e-12);
  EXPECT_NEAR(task.b()[5], 0.0, 1e-15);
  for (int i = 0; i < 5000; ++i) cycle(task);
  EXPECT_NEAR(task.displacement()[3], -4.0 / 400.0, 1e-9);  // settles at τ_e / k
  EXPECT_NEAR(task.displacement()[1], 5001 * dt * 0.1, 1e-9);  // drifts at c·τ_e
  EXPECT_NEAR(task.commandedReference()[model->jointIndexQ("panda_joint4")], -1.5 - 0.01, 1e-9);

  JointAdmittance ext(model, dt, "ext", JointAdmittance::Coordinates::All, JointAdmittance::Measurement::ExternalTorque);
  ext.setCompliance(c);
  ext.setCutoffFrequency(kInf);
  ext.setLambda(0.0);
  ext.setMeasuredTorque(tau_e);
  ext.update();
  EXPECT_NEAR(ext.b()[1], 0.1, 1e-12);
}

TEST(Admittance, BadInputIsNamed) {
  auto m = coman();
  expectInvalidArgument([&] { CartesianAdmittance(m, "l_wrist", "l_arm_fx", 1e-3, "world", "a"); }, "l_arm_ft");  // suggestion
  expectInvalidArgument([&] { CartesianAdmittance(m, "l_wrist", "LForearm", 1e-3, "world", "a"); }, "force_torque_sensors");
  expectInvalidArgument([&] { CartesianAdmittance(m, "l_wrst", "l_arm_ft", 1e-3, "world", "a"); }, "l_wrist");
  expectInvalidArgument([&] { CartesianAdmittance(m, "l_wrist", "l_arm_ft", 0.0, "world", "a"); }, "dt");
  CartesianAdmittance a(m, "l_wrist", "l_arm_ft", 1e-3, "world", "a");
  expectInvalidArgument([&] { a.setCompliance(Vector6d::Constant(-1)); }, "compliance");
  expectInvalidArgument([&] { a.setStiffness(Vector6d::Constant(std::nan(""))); }, "stiffness");
  expectInvalidArgument([&] { a.setCutoffFrequency(0); }, "cut-off");
  expectInvalidArgument([&] { a.setMeasuredWrench(Vector6d::Constant(std::nan(""))); }, "l_arm_ft");
  JointAdmittance j(m, 1e-3);
  expectInvalidArgument([&] { j.setCompliance(VectorXd::Zero(3)); }, "size nv");
  VectorXd base = VectorXd::Zero(m->nv());
  base[0] = 1;
  expectInvalidArgument([&] { j.setCompliance(base); }, "floating base");
  expectInvalidArgument([&] { j.setCompliance(-VectorXd::Ones(m->nv()) + base); }, ">= 0");
  expectInvalidArgument([&] { j.setMeasuredTorque(VectorXd::Constant(m->nv(), std::nan(""))); }, "not finite");
  expectInvalidArgument([&] { JointAdmittance(m, -1); }, "dt");
}

// Inverse dynamics on COMAN (x = [q̈ ; w_l ; w_r]): every solution satisfies the equations of motion, checked
// with the test's own arithmetic on the model's M, h and Jacobians; torques stay within the URDF limits;
// the soles do not accelerate; the wrenches respect the cones; bad input is named.
#include <gtest/gtest.h>

#include <random>

#include "common/id_problem.h"
#include "common/test_utils.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/tasks/force/com.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/model/mujoco/mujoco_model.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/stack.h"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using mot::solvers::Status;
using mot::testing::IdProblem;

namespace {

// M q̈ + h − Σ Jᵢᵀ wᵢ, from the model's own queries (not mot::dynamics::InverseDynamics).
VectorXd generalizedForces(const IdProblem& p, const VectorXd& x) {
  const auto& m = *p.model;
  const int nv = m.nv();
  MatrixXd M(nv, nv), J(6, nv);
  VectorXd h(nv);
  m.getInertiaMatrix(M);
  m.getNonlinearTerms(h);
  VectorXd f = M * x.head(nv) + h + m.jointDamping().cwiseProduct(m.getJointVelocity());  // the URDF's damping
  for (int i = 0; i < 2; ++i) {
    m.getJacobian(p.contacts->linkId(i), J);
    f -= J.transpose() * x.segment(nv + 6 * i, 6);
  }
  return f;
}

double scaleOf(const IdProblem& p, const VectorXd& x) {
  const auto& m = *p.model;
  MatrixXd M(m.nv(), m.nv());
  VectorXd h(m.nv());
  m.getInertiaMatrix(M);
  m.getNonlinearTerms(h);
  return std::max({1.0, (M * x.head(m.nv())).lpNorm<Eigen::Infinity>(), h.lpNorm<Eigen::Infinity>()});
}

}  // namespace

TEST(InverseDynamics, EverySolutionSatisfiesTheEquationsOfMotion) {
  IdProblem p;
  mot::solvers::Ihqp solver;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  const VectorXd q0 = IdProblem::standingPose(*p.model);
  mot::dynamics::InverseDynamics id(p.model, p.contacts);
  const int nv = p.model->nv();
  double worst_residual = 0, worst_load = 0;
  for (int trial = 0; trial < 25; ++trial) {
    // Perturbed joints and velocities, a CoM target off the current one.
    VectorXd q = q0, v(nv);
    for (int i = 7; i < p.model->nq(); ++i) q[i] += 0.05 * noise(rng);
    for (int i = 0; i < nv; ++i) v[i] = 0.2 * noise(rng);
    p.model->setJointPosition(q);
    p.model->setJointVelocity(v);
    p.model->update();
    Eigen::Vector3d c;
    p.model->getCOM(c);
    p.com->setReference(c + Eigen::Vector3d(0.01 * noise(rng), 0.01 * noise(rng), 0.02 * noise(rng)));
    p.stack->update();
    if (trial == 0) solver = mot::solvers::Ihqp(p.stack->problem(), IdProblem::solverOptions());
    VectorXd x;
    ASSERT_EQ(solver.solve(p.stack->problem(), x), Status::Optimal) << "trial " << trial;
    ASSERT_EQ(x.size(), nv + 12);

    const VectorXd f = generalizedForces(p, x);
    const double residual = f.head<6>().lpNorm<Eigen::Infinity>() / scaleOf(p, x);
    EXPECT_LT(residual, 1e-9) << "trial " << trial;
    worst_residual = std::max(worst_residual, residual);
    const VectorXd tau = f.tail(nv - 6), limit = p.model->effortMax().tail(nv - 6);
    for (int j = 0; j < nv - 6; ++j) {
      EXPECT_LE(std::abs(tau[j]), limit[j] * (1 + 1e-9)) << p.model->jointNameOfV(6 + j);
      worst_load = std::max(worst_load, std::abs(tau[j]) / limit[j]);
    }
    // The library's torques are the same arithmetic.
    id.compute(x.head(nv), x.tail(12));
    EXPECT_LT((id.torques() - tau).lpNorm<Eigen::Infinity>(), 1e-9 * scaleOf(p, x));
    EXPECT_LT(id.relativeBaseResidual(), 1e-9);
    // The soles do not accelerate: J q̈ + J̇ v = 0.
    for (int i = 0; i < 2; ++i) {
      MatrixXd J(6, nv);
      mot::model::Vector6d jdv;
      p.model->getJacobian(p.contacts->linkId(i), J);
      p.model->getJdotTimesV(p.contacts->linkId(i), jdv);
      EXPECT_LT((J * x.head(nv) + jdv).lpNorm<Eigen::Infinity>(), 1e-7) << "sole " << i;
    }
    // Each sole pushes (f_z ≥ 0 in its frame) within its friction cone (μ 0.8, inscribed pyramid).
    for (int i = 0; i < 2; ++i) {
      const VectorXd w = p.contacts->localWrench(x.tail(12), i);
      EXPECT_GE(w[2], -1e-6);
      EXPECT_LE(std::abs(w[0]), 0.8 * w[2] / std::sqrt(2.0) + 1e-6);
      EXPECT_LE(std::abs(w[1]), 0.8 * w[2] / std::sqrt(2.0) + 1e-6);
    }
  }
  RecordProperty("worst_relative_base_residual", std::to_string(worst_residual));
  RecordProperty("worst_torque_load", std::to_string(worst_load));
}

TEST(InverseDynamics, AtRestTheWrenchesCarryTheWeight) {
  IdProblem p;
  p.stack->update();
  mot::solvers::Ihqp solver(p.stack->problem(), IdProblem::solverOptions());
  VectorXd x;
  ASSERT_EQ(solver.solve(p.stack->problem(), x), Status::Optimal);
  const double weight = p.model->getMass() * 9.81;
  EXPECT_NEAR(x[p.model->nv() + 2] + x[p.model->nv() + 8], weight, 1e-3 * weight);
  // Nothing to do: q̈ = 0, up to the posture's trade with the wrench regularisation at its level (1e-4·‖w‖²).
  EXPECT_LT(x.head(p.model->nv()).lpNorm<Eigen::Infinity>(), 1e-4);
}

TEST(InverseDynamics, AtRestOnTheTwoRocksTheWrenchesAreThePapersForceSolution) {
  // The founding paper's second use case is the special case q̈ = 0 of inverse dynamics: the same pose
  // (ankle rolls ±45°), μ 0.5 per axis. Its force problem, solved here as tests/force/two_rocks_test.cpp
  // does: the wrenches that hold the CoM, within the cones and ±300 N, least norm.
  IdProblem::Options o;
  o.mu = 0.5;
  o.cone = mot::constraints::force::ConeLinearization::PerAxis;
  auto m = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  IdProblem p(o, IdProblem::rocksPose(*m));
  p.stack->update();
  mot::solvers::Ihqp solver(p.stack->problem(), IdProblem::solverOptions());
  VectorXd x;
  ASSERT_EQ(solver.solve(p.stack->problem(), x), Status::Optimal);
  const VectorXd w = x.tail(12);

  auto com = std::make_shared<mot::tasks::force::CoM>(p.contacts);
  auto cones = std::make_shared<mot::constraints::force::FrictionCones>(
      p.contacts, 0.5, mot::constraints::force::ConeLinearization::PerAxis);
  auto limits = std::make_shared<mot::constraints::force::WrenchLimits>(p.contacts, 300.0);
  mot::stack::AutoStack force(com << (cones + limits));
  force.update();
  mot::solvers::Ihqp force_solver(force.problem(), IdProblem::solverOptions());
  VectorXd paper;
  ASSERT_EQ(force_solver.solve(force.problem(), paper), Status::Optimal);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(w[i], paper[i], 0.1) << "wrench entry " << i;
  // The paper's figures: world forces ≈ [0, ∓51.4, 154.3] N.
  EXPECT_NEAR(w[1], -51.4, 0.1);
  EXPECT_NEAR(w[2], 154.3, 0.1);
  EXPECT_NEAR(w[7], 51.4, 0.1);
  EXPECT_NEAR(w[8], 154.3, 0.1);
  RecordProperty("largest_difference_N", std::to_string((w - paper).lpNorm<Eigen::Infinity>()));
}

TEST(InverseDynamics, TorqueLimitsBindWhenTheyMust) {
  // Limits at 30 % of the URDF's: the CoM task, asked to drop fast, is held back by the knees' torques.
  IdProblem p;
  VectorXd limits = 0.3 * p.model->effortMax();
  p.torque_limits->setLimits(limits);
  Eigen::Vector3d c;
  p.model->getCOM(c);
  p.com->setReference(c + Eigen::Vector3d(0, 0, -0.3));
  p.stack->update();
  mot::solvers::Ihqp solver(p.stack->problem(), IdProblem::solverOptions());
  VectorXd x;
  ASSERT_EQ(solver.solve(p.stack->problem(), x), Status::Optimal);
  const VectorXd tau = generalizedForces(p, x).tail(p.model->nu());
  double load = 0;
  for (int j = 0; j < p.model->nu(); ++j) load = std::max(load, std::abs(tau[j]) / limits[6 + j]);
  EXPECT_LE(load, 1 + 1e-9);
  EXPECT_GT(load, 0.999);  // a limit is active
}

TEST(InverseDynamics, BadInputIsNamed) {
  using mot::testing::expectInvalidArgument;
  namespace acc = mot::tasks::acceleration;
  IdProblem p;
  expectInvalidArgument([&] { mot::force::Contacts(p.model, {"l_sol"}); }, "l_sole");
  expectInvalidArgument([&] { acc::Contact(p.model, "r_sol"); }, "r_sole");
  // An ID problem without its dynamics.
  const auto& x = p.layout;
  auto reg = std::make_shared<mot::tasks::force::Regularization>(p.contacts);
  expectInvalidArgument([&] { mot::stack::AutoStack(x(p.com) / (x(p.posture) + x(reg))); },
                        "without its dynamics");
  // A velocity task in an acceleration problem.
  auto panda = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  expectInvalidArgument([&] { x(std::make_shared<acc::CoM>(panda)); }, "qddot");
  // A block the layout lacks.
  const auto hands_owner = std::make_shared<mot::force::Contacts>(p.model, std::vector<std::string>{"LSoftHand"});
  const auto& hands = *hands_owner;
  expectInvalidArgument([&] { x(std::make_shared<mot::tasks::force::Regularization>(hands_owner)); }, "wrench:LSoftHand");
  // DynamicFeasibility on a fixed base; contacts of another model.
  expectInvalidArgument([&] { acc::DynamicFeasibility(panda, std::make_shared<mot::force::Contacts>(panda, std::vector<std::string>{"panda_hand"})); },
                        "fixed base");
  expectInvalidArgument([&] { mot::dynamics::InverseDynamics(panda, p.contacts); }, "another model");
  // Missing effort limits: named, unless given.
  const std::string mjcf = R"(<mujoco><worldbody><body name="a"><joint name="j" type="hinge"/>
      <geom type="sphere" size="0.1" mass="1"/></body></worldbody></mujoco>)";
  auto bare = mot::model::mujoco::MujocoModel::fromMjcfString(mjcf);
  expectInvalidArgument([&] { mot::constraints::acceleration::TorqueLimits k{bare}; }, "'j' has no effort limit");
  mot::constraints::acceleration::TorqueLimits given(bare, nullptr, VectorXd::Constant(1, 2.0));
  EXPECT_EQ(given.limits()[0], 2.0);
  mot::dynamics::InverseDynamics id(p.model, p.contacts);
  expectInvalidArgument([&] { id.compute(VectorXd::Zero(3), VectorXd::Zero(12)); }, "size nv");
}

TEST(InverseDynamics, ASolverRefusesAnotherLayoutOfTheSameSize) {
  IdProblem p;
  p.stack->update();
  mot::solvers::Ihqp solver(p.stack->problem(), IdProblem::solverOptions());
  mot::solvers::Problem other = p.stack->problem();
  std::swap(other.blocks[1].name, other.blocks[2].name);  // same sizes, the wrenches swapped
  VectorXd x;
  EXPECT_EQ(solver.solve(other, x), Status::InvalidProblem);
  EXPECT_EQ(solver.solve(p.stack->problem(), x), Status::Optimal);
}

// The founding paper's second use case: COMAN standing on two rocks (ankle rolls ±45°), contact wrenches
// that compensate gravity, with and without friction cones; plus cones, CoP and centroidal checks on
// random multi-contact problems, and an infeasible request.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "common/test_utils.h"
#include "common/two_rocks_problem.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/cop.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/normal_torque.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/force/contacts.h"
#include "mot/model/mujoco/mujoco_model.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/force/wrench.h"
#include "mot/tasks/force/wrenches.h"

namespace {

using mot::constraints::force::ConeLinearization;
using mot::constraints::force::FrictionCones;
using mot::constraints::force::WrenchLimits;
using mot::force::Contacts;
using mot::solvers::Status;
using mot::stack::AutoStack;
namespace force_tasks = mot::tasks::force;

constexpr double kGravity = 9.81;

constexpr double kComanMass = 31.4639;

using Rocks = mot::testing::TwoRocksProblem;

mot::solvers::IhqpOptions forceOptions() { return Rocks::solverOptions(); }

// Largest violation of the friction pyramid (coefficient m, in each contact's own frame) and of f_z ≥ 0.
double coneViolation(const Contacts& contacts, const Eigen::VectorXd& x, double m) {
  double worst = 0;
  for (int i = 0; i < contacts.size(); ++i) {
    const Eigen::VectorXd w = contacts.localWrench(x, i);
    worst = std::max({worst, std::abs(w[0]) - m * w[2], std::abs(w[1]) - m * w[2], -w[2]});
  }
  return worst;
}

TEST(TwoRocks, PaperFiguresWithFrictionCones) {
  Rocks rocks(M_PI / 4, -M_PI / 4);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, 0.5, ConeLinearization::PerAxis);
  auto limits = std::make_shared<WrenchLimits>(rocks.contacts, 300.0);
  AutoStack stack(com << (cones + limits));
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), forceOptions());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);

  const Eigen::VectorXd left = x.segment<6>(0), right = x.segment<6>(6);
  // World wrenches ≈ [0, ∓51.4, 154.3, small torques]
  EXPECT_NEAR(left[0], 0.0, 0.1);
  EXPECT_NEAR(left[1], -51.4, 0.1);
  EXPECT_NEAR(left[2], 154.3, 0.1);
  EXPECT_NEAR(right[0], 0.0, 0.1);
  EXPECT_NEAR(right[1], 51.4, 0.1);
  EXPECT_NEAR(right[2], 154.3, 0.1);
  EXPECT_LT(left.tail<3>().norm(), 1.0);
  EXPECT_LT(right.tail<3>().norm(), 1.0);
  // In the sole frames ≈ [0, ±72.7, 145.5]: on the cone's boundary (|f_y| = μ f_z).
  const Eigen::VectorXd l = rocks.contacts->localWrench(x, 0), r = rocks.contacts->localWrench(x, 1);
  EXPECT_NEAR(l[0], 0.0, 0.1);
  EXPECT_NEAR(std::abs(l[1]), 72.7, 0.1);
  EXPECT_NEAR(l[2], 145.5, 0.1);
  EXPECT_NEAR(std::abs(r[1]), 72.7, 0.1);
  EXPECT_NEAR(r[2], 145.5, 0.1);
  EXPECT_NEAR(std::abs(l[1]), 0.5 * l[2], 1e-6);
  EXPECT_LT(coneViolation(*rocks.contacts, x, 0.5), 1e-9);
  // Gravity compensated: Σ f_z = m g.
  EXPECT_NEAR(left[2] + right[2], kComanMass * kGravity, 1e-3);
  EXPECT_NEAR(left[2] + right[2], rocks.model->getMass() * kGravity, 1e-6);
}

TEST(TwoRocks, WithoutConesTheForcesLeaveTheCone) {
  Rocks rocks(M_PI / 4, -M_PI / 4);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  AutoStack stack{mot::stack::Stack(com)};
  stack.update();
  mot::solvers::Ehqp solver(stack.problem());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);
  for (int i = 0; i < 2; ++i) {
    const Eigen::VectorXd w = x.segment<6>(6 * i);
    EXPECT_NEAR(w[0], 0.0, 0.1);
    EXPECT_NEAR(w[1], 0.0, 0.1);
    EXPECT_NEAR(w[2], 154.3, 0.1);
    const Eigen::VectorXd local = rocks.contacts->localWrench(x, i);
    EXPECT_NEAR(std::abs(local[1]), 109.1, 0.1);
    EXPECT_NEAR(local[2], 109.1, 0.1);
  }
  EXPECT_NEAR(x[2] + x[8], rocks.model->getMass() * kGravity, 1e-6);
  // |f_y| = f_z in the sole frames: outside the μ = 0.5 cone.
  EXPECT_GT(coneViolation(*rocks.contacts, x, 0.5), 50.0);
}

TEST(TwoRocks, InscribedPyramidIsStricter) {
  Rocks rocks(M_PI / 4, -M_PI / 4);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, 0.5);  // default: inscribed, μ/√2
  EXPECT_EQ(cones->linearization(), ConeLinearization::Inscribed);
  AutoStack stack(com << cones);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), forceOptions());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);
  const Eigen::VectorXd l = rocks.contacts->localWrench(x, 0);
  EXPECT_NEAR(std::abs(l[1]), 0.5 / std::sqrt(2.0) * l[2], 1e-6);  // on the inscribed pyramid's face
  EXPECT_LT(coneViolation(*rocks.contacts, x, 0.5 / std::sqrt(2.0)), 1e-9);
  EXPECT_NEAR(x[2] + x[8], rocks.model->getMass() * kGravity, 1e-6);
}

TEST(TwoRocks, ConesAboutAWorldNormalBoundTheWorldForces) {
  // Point feet whose frames turn with the leg: the cone about the ground's normal, not the link's z. On the
  // rocks the world-z pyramid admits the vertical minimum-norm forces that the soles' cones refuse.
  Rocks rocks(M_PI / 4, -M_PI / 4);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, 0.5);
  cones->setWorldNormal(Eigen::Vector3d(0, 0, 2));  // normalised
  AutoStack stack(com << cones);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), forceOptions());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);
  const double m = 0.5 / std::sqrt(2.0);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d f = x.segment<3>(6 * i);  // world axes
    EXPECT_LE(std::abs(f.x()), m * f.z() + 1e-9);
    EXPECT_LE(std::abs(f.y()), m * f.z() + 1e-9);
  }
  EXPECT_GT(coneViolation(*rocks.contacts, x, 0.5), 1.0);  // outside the soles' own cones
  EXPECT_NEAR(x[2] + x[8], rocks.model->getMass() * kGravity, 1e-6);
  mot::testing::expectInvalidArgument([&] { cones->setWorldNormal(Eigen::Vector3d::Zero()); }, "non-zero");
}

TEST(TwoRocks, UnreachableObjectiveLeavesAResidual) {
  // Both soles on one 45° slope: the net force must be vertical, which needs |f_t| = f_z in the sole frame.
  // As an objective, the CoM task then keeps a residual (the best the cones allow), reported by its cost.
  Rocks rocks(M_PI / 4, M_PI / 4);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, 1.5, ConeLinearization::PerAxis);
  AutoStack stack(com << cones);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), forceOptions());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);  // μ = 1.5 holds the robot
  EXPECT_LT(com->computeCost(x), 1e-9);
  cones->setFrictionCoefficient(Eigen::Vector2d(0.05, 0.05));
  stack.update();
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);
  EXPECT_GT(com->computeCost(x), 100.0);  // ½‖A x − b‖²: far from m g
  EXPECT_LT(coneViolation(*rocks.contacts, x, 0.05), 1e-9);
}

TEST(TwoRocks, InfeasibleAsHardConstraint) {
  // Gravity compensation as a hard constraint (stack << task): now the solver must say Infeasible.
  Rocks rocks(M_PI / 4, M_PI / 4);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  auto regularization = std::make_shared<force_tasks::Regularization>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, 1.5, ConeLinearization::PerAxis);
  AutoStack stack((mot::stack::Stack(regularization) << cones) << com);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), forceOptions());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);
  EXPECT_NEAR(x[2] + x[8], rocks.model->getMass() * kGravity, 1e-6);
  const Eigen::VectorXd good = x;
  cones->setFrictionCoefficient(Eigen::Vector2d(0.05, 0.05));
  stack.update();
  Status status = Status::Optimal;
  EXPECT_NO_THROW(status = solver.solve(stack.problem(), x));
  EXPECT_EQ(status, Status::Infeasible);
  EXPECT_EQ(x, good);
  EXPECT_EQ(solver.solution(), good);
}

// Centroidal equations evaluated independently of force::CoM's matrix.
Eigen::Matrix<double, 6, 1> centroidalWrench(const Contacts& contacts, const Eigen::VectorXd& x) {
  const auto& model = contacts.model();
  Eigen::Vector3d c;
  model.getCOM(c);
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < contacts.size(); ++i) {
    Eigen::Isometry3d T;
    contacts.pose(i, T);
    const Eigen::Vector3d f = x.segment<3>(contacts.offset(i));
    sum.head<3>() += f;
    sum.tail<3>() += (T.translation() - c).cross(f);
    if (contacts.type() == mot::force::ContactType::Surface) sum.tail<3>() += x.segment<3>(contacts.offset(i) + 3);
  }
  return sum;
}

class MultiContact : public ::testing::TestWithParam<int> {};

TEST_P(MultiContact, CentroidalEquationsAndConesHold) {
  const int count = GetParam();
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  std::vector<std::string> links = {"l_sole", "r_sole", "l_wrist", "r_wrist"};
  links.resize(static_cast<std::size_t>(count));
  std::mt19937 rng(17 + count);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd q0(model->nq());
  model->neutral(q0);
  for (int k = 0; k < 20; ++k) {
    // feet roughly flat (legs ±0.2 rad), arms anywhere in ±1 rad; a random desired motion
    Eigen::VectorXd q = q0;
    for (int i = 7; i < model->nq(); ++i) {
      const bool leg = model->jointNames()[static_cast<std::size_t>(i - 6)].find("Hip") != std::string::npos ||
                       model->jointNames()[static_cast<std::size_t>(i - 6)].find("Knee") != std::string::npos ||
                       model->jointNames()[static_cast<std::size_t>(i - 6)].find("Ank") != std::string::npos;
      q[i] = (leg ? 0.2 : 1.0) * u(rng);
    }
    model->setJointPosition(q);
    model->update();
    const auto contacts_owner = std::make_shared<Contacts>(model, links);
    const auto& contacts = *contacts_owner;
    auto com = std::make_shared<force_tasks::CoM>(contacts_owner);
    const Eigen::Vector3d acceleration(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
    const Eigen::Vector3d angular_rate(2 * u(rng), 2 * u(rng), 2 * u(rng));
    com->setAccelerationReference(acceleration);
    com->setAngularMomentumRateReference(angular_rate);
    auto cones = std::make_shared<FrictionCones>(contacts_owner, 0.8);
    auto limits = std::make_shared<WrenchLimits>(contacts_owner, 1000.0);
    auto cop = std::make_shared<mot::constraints::force::CoP>(contacts_owner, mot::constraints::force::Rectangle{-0.1, 0.1, -0.05, 0.05});
    // the CoP rectangle binds the feet only: the hands get a generous one
    for (std::size_t i = 2; i < links.size(); ++i) cop->setRectangle(links[i], {-1, 1, -1, 1});
    auto regularization = std::make_shared<force_tasks::Regularization>(contacts_owner);
    AutoStack stack((com / regularization) << (cones + limits + cop));
    stack.update();
    mot::solvers::Ihqp solver(stack.problem(), forceOptions());
    Eigen::VectorXd x;
    ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal) << "configuration " << k;
    const auto wrench = centroidalWrench(contacts, x);
    const double m = model->getMass();
    EXPECT_LT((wrench.head<3>() - m * (acceleration - model->gravityVector())).norm(), 1e-6) << "configuration " << k;
    EXPECT_LT((wrench.tail<3>() - angular_rate).norm(), 1e-6) << "configuration " << k;
    EXPECT_LT(coneViolation(contacts, x, 0.8 / std::sqrt(2.0)), 1e-9) << "configuration " << k;
    for (int i = 0; i < contacts.size(); ++i) {
      const Eigen::VectorXd w = contacts.localWrench(x, i);
      const auto& r = cop->rectangle(i);
      // CoP = (−τ_y, τ_x) / f_z inside the rectangle (checked multiplied by f_z ≥ 0)
      EXPECT_LE(-w[4], r.x_max * w[2] + 1e-9);
      EXPECT_GE(-w[4], r.x_min * w[2] - 1e-9);
      EXPECT_LE(w[3], r.y_max * w[2] + 1e-9);
      EXPECT_GE(w[3], r.y_min * w[2] - 1e-9);
    }
    EXPECT_LE(x.cwiseAbs().maxCoeff(), 1000.0 + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Contacts, MultiContact, ::testing::Values(3, 4));

TEST(ForceTasks, WrenchTracksItsReference) {
  Rocks rocks(0, 0);
  auto wrench = std::make_shared<force_tasks::Wrench>(rocks.contacts, "r_sole");
  Eigen::VectorXd reference(6);
  reference << 1, 2, 100, 0.1, -0.2, 0.3;
  wrench->setReference(reference);
  wrench->update();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(12);
  x.segment<6>(6) = reference;
  EXPECT_NEAR(wrench->computeCost(x), 0.0, 1e-15);
  EXPECT_TRUE(wrench->A().middleCols(6, 6).isIdentity(0.0));
  EXPECT_TRUE(wrench->A().leftCols(6).isZero(0.0));
  EXPECT_THROW(force_tasks::Wrench(rocks.contacts, "r_sol"), std::invalid_argument);
}

TEST(ForceTasks, NormalTorqueBoundsTheYawTorque) {
  // Flat feet, a demanded yaw rate of the angular momentum larger than the feet can transmit.
  Rocks rocks(0, 0);
  auto com = std::make_shared<force_tasks::CoM>(rocks.contacts);
  com->setAngularMomentumRateReference(Eigen::Vector3d(0, 0, 200));
  const double X = 0.1, Y = 0.05, mu = 0.5;
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, mu, ConeLinearization::PerAxis);
  auto cop = std::make_shared<mot::constraints::force::CoP>(rocks.contacts, mot::constraints::force::Rectangle{-X, X, -Y, Y});
  auto yaw = std::make_shared<mot::constraints::force::NormalTorque>(rocks.contacts, X, Y, mu);
  AutoStack stack(com << (cones + cop + yaw));
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), forceOptions());
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(stack.problem(), x), Status::Optimal);
  for (int i = 0; i < 2; ++i) {
    const Eigen::VectorXd w = rocks.contacts->localWrench(x, i);
    const double tau_max = mu * (X + Y) * w[2] - std::abs(Y * w[0] + mu * w[3]) - std::abs(X * w[1] + mu * w[4]);
    const double tau_min = -mu * (X + Y) * w[2] + std::abs(Y * w[0] - mu * w[3]) + std::abs(X * w[1] - mu * w[4]);
    EXPECT_LE(w[5], tau_max + 1e-9);
    EXPECT_GE(w[5], tau_min - 1e-9);
  }
  // The yaw demand is what gives: the feet deliver less than 200 N m about z.
  const auto wrench = centroidalWrench(*rocks.contacts, x);
  EXPECT_LT(wrench[5], 150.0);
  EXPECT_GT(wrench[5], 0.0);
}

}  // namespace

// Stacks solved by MoT's iHQP: strict priority, and Cartesian convergence on real robots.
#include <gtest/gtest.h>

#include <random>

#include "common/test_utils.h"
#include "tasks/stack_helpers.h"
#include "mot/constraints/constant.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/constant.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/minimum_velocity.h"
#include "mot/tasks/velocity/postural.h"

using namespace mot;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
using mot::testing::coman;
using mot::testing::panda;
using mot::testing::setState;
tasks::Constant::Ptr randomTask(const std::string& name, int rows, int n, std::mt19937& rng) {
  std::normal_distribution<double> N;
  MatrixXd A(rows, n);
  VectorXd b(rows);
  for (int i = 0; i < rows; ++i) {
    b[i] = N(rng);
    for (int j = 0; j < n; ++j) A(i, j) = N(rng);
  }
  return std::make_shared<tasks::Constant>(name, A, b);
}
}  // namespace

TEST(Hierarchy, StrictPriorityIgnoresConflictingLowerLevel) {
  std::mt19937 rng(30);
  const int n = 8;
  auto high = randomTask("high", 5, n, rng);
  auto low = randomTask("low", 6, n, rng);  // conflicts: 5 + 6 > 8
  auto bounds = std::make_shared<constraints::Constant>("b", VectorXd::Constant(n, -2.0), VectorXd::Constant(n, 2.0));
  stack::AutoStack alone(stack::Stack(high) << bounds);
  stack::AutoStack both((high / low) << bounds);
  solvers::Ihqp s1(alone.problem()), s2(both.problem());
  VectorXd x1, x2;
  ASSERT_EQ(s1.solve(alone.problem(), x1), solvers::Status::Optimal);
  ASSERT_EQ(s2.solve(both.problem(), x2), solvers::Status::Optimal);
  const VectorXd r1 = high->A() * x1 - high->b(), r2 = high->A() * x2 - high->b();
  EXPECT_LT((r1 - r2).cwiseAbs().maxCoeff(), 1e-9);
  // The lower level did change x (it used the remaining freedom).
  EXPECT_GT((x1 - x2).norm(), 1e-3);
  // And the reverse order gives a different top residual: the order matters.
  stack::AutoStack reversed((low / high) << bounds);
  solvers::Ihqp s3(reversed.problem());
  VectorXd x3;
  ASSERT_EQ(s3.solve(reversed.problem(), x3), solvers::Status::Optimal);
  EXPECT_GT(((high->A() * x3 - high->b()) - r1).norm(), 1e-3);
}

namespace {

// Runs `cycles` of: model.update → stack.update → solve → integrate. Returns false on a solver failure.
bool run(model::ModelInterface& model, stack::AutoStack& as, solvers::Ihqp& solver, VectorXd& q, double dt, int cycles,
         const std::function<bool()>& done, const std::function<void(VectorXd&)>& tweak = {}) {
  VectorXd v;
  for (int k = 0; k < cycles; ++k) {
    setState(model, q);
    as.update();
    if (done()) return true;
    if (solver.solve(as.problem(), v) != solvers::Status::Optimal) return false;
    if (tweak) tweak(v);
    model.integrate(q, v, dt, q);
  }
  setState(model, q);
  as.update();
  return done();
}

struct ConvergenceCase {
  const char* robot;
  const char* link;
  const char* base;
};

}  // namespace

class CartesianConvergence : public ::testing::TestWithParam<ConvergenceCase> {};

TEST_P(CartesianConvergence, ReachesRandomReachableTargets) {
  const ConvergenceCase c = GetParam();
  auto model = std::string(c.robot) == "coman" ? coman() : panda();
  std::mt19937 rng(31);
  const double dt = 0.01;
  const bool relative = std::string(c.base) != "world";
  int converged = 0;
  for (int trial = 0; trial < 20; ++trial) {
    VectorXd q = mot::testing::randomConfiguration(*model, rng);
    const VectorXd q_target = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q_target);
    auto cart = std::make_shared<tasks::velocity::Cartesian>(model, c.link, c.base, "ee");
    const Eigen::Isometry3d target = cart->reference();  // pose at another configuration: reachable
    setState(*model, q);
    cart->setLambda(0.5 / dt);
    auto reg = std::make_shared<tasks::velocity::MinimumVelocity>(model);
    // No joint limits here: with them, a local method can be trapped against a limit on the way to a
    // target that is reachable only around it (the constrained case is exercised by the squat test).
    stack::AutoStack as(cart / reg);
    solvers::Ihqp solver(as.problem());
    // With a base link, the base keeps moving (a constant twist of the floating base): the relative pose
    // must converge anyway.
    std::function<void(VectorXd&)> tweak;
    if (relative && model->isFloatingBase())
      tweak = [](VectorXd& v) { v.head<6>() << 0.2, -0.1, 0.05, 0.1, 0.2, -0.3; };
    const bool ok = run(*model, as, solver, q, dt, 1000, [&] {
      return cart->error().head<3>().norm() < 1e-4 && cart->error().tail<3>().norm() < 1e-3;
    }, tweak);
    if (ok) ++converged;
    EXPECT_TRUE(ok) << c.robot << " " << c.link << " trial " << trial << ": |e_p| = " << cart->error().head<3>().norm()
                    << ", |e_o| = " << cart->error().tail<3>().norm();
    (void)target;
  }
  EXPECT_EQ(converged, 20);
}

INSTANTIATE_TEST_SUITE_P(Robots, CartesianConvergence,
                         ::testing::Values(ConvergenceCase{"panda", "panda_link8", "world"},
                                           ConvergenceCase{"coman", "l_wrist", "world"},
                                           ConvergenceCase{"coman", "l_wrist", "Waist"}));

TEST(Hierarchy, SquatStackRuns) {
  // The paper's squat: feet fixed, CoM down 10 cm, wrists held, posture, under joint and velocity limits.
  auto model = coman();
  VectorXd q(model->nq());
  model->neutral(q);
  // Knees bent a little so the squat is not at a singularity.
  for (const char* j : {"LKneeSag", "RKneeSag"}) q[model->jointIndexQ(j)] = 0.3;
  for (const char* j : {"LHipSag", "RHipSag"}) q[model->jointIndexQ(j)] = -0.15;
  for (const char* j : {"LAnkSag", "RAnkSag"}) q[model->jointIndexQ(j)] = -0.15;
  setState(*model, q);
  const double dt = 0.01;
  using namespace mot::tasks::velocity;
  auto lfoot = std::make_shared<Cartesian>(model, "l_sole", "world", "lfoot");
  auto rfoot = std::make_shared<Cartesian>(model, "r_sole", "world", "rfoot");
  auto com = std::make_shared<CoM>(model);
  auto lwrist = std::make_shared<Cartesian>(model, "l_wrist", "DWYTorso", "lwrist");
  auto rwrist = std::make_shared<Cartesian>(model, "r_wrist", "DWYTorso", "rwrist");
  auto posture = std::make_shared<Postural>(model);
  auto joint_limits = std::make_shared<constraints::velocity::JointLimits>(model, dt);
  auto velocity_limits = std::make_shared<constraints::velocity::VelocityLimits>(model);
  for (auto* t : std::initializer_list<tasks::Task*>{lfoot.get(), rfoot.get(), com.get(), lwrist.get(), rwrist.get()})
    t->setLambda(5.0);
  Eigen::Vector3d c0 = com->reference();
  com->setReference(c0 - Eigen::Vector3d(0, 0, 0.05));
  stack::AutoStack as(((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits);
  solvers::Ihqp solver(as.problem());
  VectorXd v;
  for (int k = 0; k < 300; ++k) {
    setState(*model, q);
    as.update();
    ASSERT_EQ(solver.solve(as.problem(), v), solvers::Status::Optimal) << "cycle " << k << " level " << solver.failedLevel() << "\nlb " << as.problem().lower_bound.transpose() << "\nub " << as.problem().upper_bound.transpose() << "\nv " << v.transpose();
    EXPECT_LT(as.constraintViolation(v), 1e-6);
    model->integrate(q, v, dt, q);
  }
  setState(*model, q);
  as.update();
  EXPECT_LT(com->error().norm(), 1e-3);
  EXPECT_LT(lfoot->error().norm(), 1e-4);
  EXPECT_LT(rfoot->error().norm(), 1e-4);
}

// Layout: named blocks of x, and tasks and constraints placed at their blocks' columns.
#include <gtest/gtest.h>

#include <limits>

#include "common/test_utils.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/layout.h"
#include "mot/stack/placed.h"
#include "mot/stack/stack.h"
#include "mot/tasks/force/wrench.h"
#include "mot/tasks/velocity/postural.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/tasks/acceleration/postural.h"
#include "mot/tasks/velocity/cartesian.h"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using mot::stack::Layout;
using mot::testing::expectInvalidArgument;

namespace {

// A task on blocks b, a: A = [1 2 3 ; 4 5 6] with columns [b (1) ; a (2)], with a memory of its last x.
class Probe : public mot::tasks::Task {
 public:
  Probe() : Task("probe", 2, 3, true) {
    setBlocks({{"b", 1}, {"a", 2}});
    last_.setZero(3);
  }
  VectorXd last_;
  void afterSolve(const Eigen::Ref<const VectorXd>& x) override { last_ = x; }

 protected:
  void computeAB() override {
    A_ << 1, 2, 3, 4, 5, 6;
    b_ << 7, 8;
    c_ << 0.1, 0.2, 0.3;
  }
};

}  // namespace

TEST(Layout, BlocksHaveOffsetsAndNames) {
  Layout x({{"a", 2}, {"b", 1}, {"c", 3}});
  EXPECT_EQ(x.n(), 6);
  EXPECT_EQ(x.offset("c"), 3);
  EXPECT_EQ(x.size("a"), 2);
  VectorXd v = VectorXd::LinSpaced(6, 0, 5);
  EXPECT_EQ(x.segment(v, "c")[0], 3.0);
  expectInvalidArgument([&] { x.offset("d"); }, "unknown block of x 'd'");
  expectInvalidArgument([&] { Layout({{"a", 2}, {"a", 1}}); }, "named twice");
  expectInvalidArgument([&] { Layout({{"a", 0}}); }, "positive size");
  EXPECT_EQ(x.variableNames()[3], "c[0]");
}

TEST(Layout, PlacesColumnsAtTheirBlocks) {
  Layout x({{"a", 2}, {"z", 2}, {"b", 1}});
  auto probe = std::make_shared<Probe>();
  auto placed = x(probe);
  ASSERT_NE(placed.get(), probe.get());
  placed->update();
  MatrixXd expected(2, 5);
  expected << 2, 3, 0, 0, 1, 5, 6, 0, 0, 4;
  EXPECT_EQ(placed->A(), expected);
  EXPECT_EQ(placed->b(), probe->b());
  VectorXd c(5);
  c << 0.2, 0.3, 0, 0, 0.1;
  EXPECT_LT((placed->c() - c).norm(), 1e-15);
  EXPECT_EQ(placed->name(), "probe");
  EXPECT_EQ(placed->blocks().size(), 3u);
  // The cost is the same at the same variables.
  VectorXd xv(5);
  xv << 1, 2, 9, 9, 3;
  VectorXd local(3);
  local << 3, 1, 2;
  EXPECT_NEAR(placed->computeCost(xv), probe->computeCost(local), 1e-12);

  // In a stack: solved, and the after-solve hook gets the task's own columns.
  mot::stack::AutoStack as(placed);
  EXPECT_EQ(as.blocks().size(), 3u);
  as.update();
  mot::solvers::Ihqp solver(as.problem());
  VectorXd sol;
  ASSERT_EQ(solver.solve(as.problem(), sol), mot::solvers::Status::Optimal);
  as.afterSolve(mot::solvers::Status::Optimal, sol);
  EXPECT_DOUBLE_EQ(probe->last_[0], sol[4]);
  EXPECT_DOUBLE_EQ(probe->last_[1], sol[0]);
  EXPECT_DOUBLE_EQ(probe->last_[2], sol[1]);
}

TEST(Layout, ConstraintsKeepTheirBoundsAtTheirColumns) {
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  model->setJointPosition(q);
  model->update();
  const auto contacts_owner = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
  const auto& contacts = *contacts_owner;
  const auto x = Layout::inverseDynamics(*model, contacts);
  EXPECT_EQ(x.n(), model->nv() + 12);
  EXPECT_EQ(x.offset("wrench:r_sole"), model->nv() + 6);
  auto limits = std::make_shared<mot::constraints::force::WrenchLimits>(contacts_owner, -VectorXd::Constant(6, 100),
                                                                       VectorXd::Constant(6, 100));
  auto placed = x(limits);
  placed->update();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(placed->lowerBound()[0], -kInf);
  EXPECT_EQ(placed->upperBound()[model->nv()], 100.0);
  EXPECT_EQ(placed->upperBound()[x.n() - 1], 100.0);
  // A force problem's layout is its tasks' own: no copy.
  const auto f = Layout::forces(contacts);
  EXPECT_EQ(f(limits).get(), limits.get());
  auto w = std::make_shared<mot::tasks::force::Wrench>(contacts_owner, "l_sole");
  EXPECT_EQ(f(w).get(), w.get());
  // A velocity task is on x = v: it fits a velocity layout only.
  auto posture = std::make_shared<mot::tasks::velocity::Postural>(model);
  EXPECT_EQ(Layout::velocity(*model)(posture).get(), posture.get());
  expectInvalidArgument([&] { x(posture); }, "is a velocity task (x = v)");
  // Tasks on different blocks do not mix unplaced.
  expectInvalidArgument([&] { mot::stack::AutoStack as(w / posture); }, "variables");
}

// Every velocity task and constraint declares x = v: one beside an acceleration task (same n on a fixed
// base, so nothing else tells them apart) is refused by name; it was accepted and solved, x meaning q̈ for one
// and v for the other.
TEST(Layout, VelocityAndAccelerationFamiliesDoNotMix) {
  auto panda = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  Eigen::VectorXd q(panda->nq());
  panda->neutral(q);
  panda->setJointPosition(q);
  panda->update();
  auto acc_posture = std::make_shared<mot::tasks::acceleration::Postural>(panda);
  auto hand = std::make_shared<mot::tasks::velocity::Cartesian>(panda, "panda_hand", "world", "hand");
  ASSERT_EQ(acc_posture->n(), hand->n());
  expectInvalidArgument([&] { mot::stack::AutoStack as(acc_posture / hand); },
                        "task 'hand' is on [v (9)], task 'postural' on [qddot (9)]: a velocity task or constraint");
  auto limits = std::make_shared<mot::constraints::velocity::VelocityLimits>(panda);
  expectInvalidArgument([&] { mot::stack::AutoStack as(acc_posture << limits); }, "a velocity task or constraint");
  // Each family alone is fine.
  EXPECT_NO_THROW(mot::stack::AutoStack(hand << limits));
  EXPECT_NO_THROW(mot::stack::AutoStack{acc_posture});
}

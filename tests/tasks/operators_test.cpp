// The Math of Tasks operators on constant tasks: each test shows the effect on the solution.
#include <gtest/gtest.h>

#include <random>

#include "mot/constraints/aggregated.h"
#include "mot/constraints/constant.h"
#include "mot/constraints/sub_constraint.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/constant.h"
#include "mot/tasks/sub_task.h"
#include "tasks/stack_helpers.h"
#include "mot/common/math.h"

using namespace mot;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

using mot::kInf;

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

constraints::Constant::Ptr box(const std::string& name, const VectorXd& lo, const VectorXd& hi) {
  return std::make_shared<constraints::Constant>(name, lo, hi);
}

}  // namespace

TEST(Operators, SumWithWeightsIsWeightedLeastSquares) {
  std::mt19937 rng(1);
  const int n = 5;
  auto t1 = randomTask("t1", 4, n, rng), t2 = randomTask("t2", 3, n, rng);
  MatrixXd W2 = MatrixXd::Identity(3, 3);
  W2(0, 0) = 3;
  W2(1, 2) = W2(2, 1) = 0.5;
  t2->setWeight(W2);
  auto sum = 2.5 * t1 + t2;
  sum->update();
  ASSERT_EQ(sum->rows(), 7);

  // Hand-built: stack A, b; W = blkdiag(2.5 I, W2).
  MatrixXd A(7, n);
  A << t1->A(), t2->A();
  VectorXd b(7);
  b << t1->b(), t2->b();
  MatrixXd W = MatrixXd::Zero(7, 7);
  W.topLeftCorner(4, 4) = 2.5 * MatrixXd::Identity(4, 4);
  W.bottomRightCorner(3, 3) = W2;
  EXPECT_TRUE(sum->A().isApprox(A));
  EXPECT_TRUE(sum->W().isApprox(W, 1e-14));
  const VectorXd x_ref = mot::testing::weightedLeastSquares(A, b, W);

  stack::AutoStack as(sum);
  const VectorXd x = mot::testing::weightedLeastSquares(as.problem().levels[0].A, as.problem().levels[0].b,
                                                   as.problem().levels[0].W);
  EXPECT_LT((x - x_ref).norm(), 1e-10);
  // The cost of the sum is the weighted sum of the costs.
  EXPECT_NEAR(sum->computeCost(x), 2.5 * t1->computeCost(x) + t2->computeCost(x), 1e-10);
  // ... and the weight changed the solution compared with the unweighted sum.
  auto plain = t1 + t2;
  plain->update();
  const VectorXd x_plain = mot::testing::weightedLeastSquares(plain->A(), plain->b(), plain->W());
  EXPECT_GT((x_plain - x).norm(), 1e-3);
  // t1 itself was not changed by 2.5 * t1.
  EXPECT_TRUE(t1->W().isIdentity(0.0));
}

TEST(Operators, SumFlattensTemporariesButKeepsNamedAggregates) {
  std::mt19937 rng(2);
  auto a = randomTask("a", 1, 3, rng), b = randomTask("b", 1, 3, rng), c = randomTask("c", 1, 3, rng);
  auto flat = a + b + c;
  EXPECT_EQ(flat->children().size(), 3u);
  auto ab = a + b;
  auto nested = ab + c;
  EXPECT_EQ(nested->children().size(), 2u);
  ab->setWeight(4.0);  // acts through `nested`
  nested->update();
  EXPECT_DOUBLE_EQ(nested->W()(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(nested->W()(2, 2), 1.0);
}

TEST(Operators, SubTaskSelectsRows) {
  std::mt19937 rng(3);
  auto t = randomTask("t", 5, 4, rng);
  MatrixXd W = MatrixXd::Identity(5, 5);
  W.diagonal() << 1, 2, 3, 4, 5;
  t->setWeight(W);
  auto sub = t % Rows{3, 1};
  sub->update();
  ASSERT_EQ(sub->rows(), 2);
  EXPECT_TRUE(sub->A().row(0).isApprox(t->A().row(3)));
  EXPECT_TRUE(sub->A().row(1).isApprox(t->A().row(1)));
  EXPECT_DOUBLE_EQ(sub->b()[0], t->b()[3]);
  EXPECT_DOUBLE_EQ(sub->W()(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(sub->W()(1, 1), 2.0);
  // Solving only rows {3, 1}: those two rows are met exactly (4 unknowns, 2 rows), the others are not.
  stack::AutoStack as(sub);
  const VectorXd x = mot::testing::solveLevel(as.problem(), 0);
  EXPECT_NEAR(t->A().row(3).dot(x), t->b()[3], 1e-6);
  EXPECT_NEAR(t->A().row(1).dot(x), t->b()[1], 1e-6);
  EXPECT_THROW(t % Rows({5}), std::invalid_argument);
  EXPECT_THROW(t % Rows({1, 1}), std::invalid_argument);
}

TEST(Operators, MaskKeepsMaskedJointsStill) {
  const int n = 4;
  // Reach x = (1, 2, 3, 4) with joint 1 and 3 masked.
  auto t = std::make_shared<tasks::Constant>("t", MatrixXd::Identity(n, n), VectorXd::LinSpaced(n, 1, 4));
  auto reg = std::make_shared<tasks::Constant>("reg", 1e-3 * MatrixXd::Identity(n, n), VectorXd::Zero(n));
  t->setActiveJointsMask({true, false, true, false});
  auto sum = t + reg;
  stack::AutoStack as(sum);
  const VectorXd x = mot::testing::solveLevel(as.problem(), 0);
  EXPECT_NEAR(x[1], 0.0, 1e-9);
  EXPECT_NEAR(x[3], 0.0, 1e-9);
  EXPECT_NEAR(x[0], 1.0, 1e-5);
  EXPECT_NEAR(x[2], 3.0, 1e-5);
  EXPECT_TRUE(t->A().col(1).isZero(0.0));
  EXPECT_THROW(t->setActiveJointsMask({true}), std::invalid_argument);
}

TEST(Operators, InactiveTaskHasNoEffect) {
  std::mt19937 rng(4);
  auto t1 = randomTask("t1", 3, 3, rng), t2 = randomTask("t2", 3, 3, rng);
  auto sum = t1 + t2;
  stack::AutoStack as(sum);
  const VectorXd x_both = mot::testing::solveLevel(as.problem(), 0);
  t2->setActive(false);
  as.update();
  const VectorXd x_alone = mot::testing::solveLevel(as.problem(), 0);
  EXPECT_EQ(as.problem().levels[0].rows(), 6);  // size kept
  EXPECT_LT((x_alone - t1->A().lu().solve(t1->b())).norm(), 1e-6);
  EXPECT_GT((x_both - x_alone).norm(), 1e-3);
  t2->setActive(true);
  as.update();
  EXPECT_LT((mot::testing::solveLevel(as.problem(), 0) - x_both).norm(), 1e-9);
}

TEST(Operators, LocalConstraintDoesNotBindLevelsAbove) {
  const int n = 2;
  auto high = std::make_shared<tasks::Constant>("high", MatrixXd::Identity(n, n), VectorXd::Ones(n));
  auto low = std::make_shared<tasks::Constant>("low", MatrixXd::Identity(n, n), VectorXd::Zero(n));
  auto limit = box("limit", VectorXd::Constant(n, -kInf), VectorXd::Constant(n, 0.5));

  stack::AutoStack local(high / (low << limit));
  const auto& pl = local.problem();
  EXPECT_EQ(pl.levels[0].constraints.rows(), 0);
  EXPECT_EQ(pl.levels[1].constraints.rows(), n);  // the bound as identity rows, local to level 1
  EXPECT_EQ(pl.lower_bound.size(), 0);
  const VectorXd x_local = mot::testing::solveLevel(pl, 0);
  EXPECT_NEAR(x_local[0], 1.0, 1e-6);  // level 0 reaches its target: the limit is not its business

  stack::AutoStack global((high / low) << limit);
  const auto& pg = global.problem();
  EXPECT_EQ(pg.levels[1].constraints.rows(), 0);
  ASSERT_EQ(pg.upper_bound.size(), n);
  const VectorXd x_global = mot::testing::solveLevel(pg, 0);
  EXPECT_NEAR(x_global[0], 0.5, 1e-6);  // a global limit binds the top level too
  EXPECT_NEAR(x_global[1], 0.5, 1e-6);
  // And the local constraint does bind its own level.
  const VectorXd x_low = mot::testing::solveLevel(pl, 1);
  EXPECT_LE(x_low.maxCoeff(), 0.5 + 1e-6);
}

TEST(Operators, DuplicateConstraintsAreKeptOnce) {
  const int n = 3;
  auto t = std::make_shared<tasks::Constant>("t", MatrixXd::Identity(n, n), VectorXd::Ones(n));
  MatrixXd C = MatrixXd::Ones(1, n);
  auto row = std::make_shared<constraints::Constant>("row", C, VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 1.0));
  stack::AutoStack as(((t / t) << row << row) << row);
  EXPECT_EQ(as.problem().global.rows(), 1);
  stack::AutoStack local(t << row << row);
  EXPECT_EQ(local.problem().levels[0].constraints.rows(), 1);
  auto sum = row + row;
  EXPECT_EQ(sum->childConstraints().size(), 1u);
  // The same task in two levels is updated once per cycle.
  int count = 0;
  for (auto* task : as.tasksInUpdateOrder()) count += task == t.get();
  EXPECT_EQ(count, 1);
}

TEST(Operators, BoundsIntersect) {
  const int n = 3;
  auto c1 = box("c1", VectorXd::Constant(n, -1.0), VectorXd::Constant(n, 2.0));
  VectorXd lo(n), hi(n);
  lo << -3, 0.5, -kInf;
  hi << 1, 3, 0.25;
  auto c2 = box("c2", lo, hi);
  auto both = c1 + c2;
  both->update();
  EXPECT_EQ(both->lowerBound(), (VectorXd(n) << -1, 0.5, -1).finished());
  EXPECT_EQ(both->upperBound(), (VectorXd(n) << 1, 2, 0.25).finished());
  // Two global bound constraints in a stack intersect too, and the solution respects both.
  auto t = std::make_shared<tasks::Constant>("t", MatrixXd::Identity(n, n), VectorXd::Constant(n, 5.0));
  stack::AutoStack as(t << c1 << c2);  // local: identity rows of both
  stack::AutoStack ag(tasks::Task::Ptr(t) / t << c1 << c2);
  EXPECT_EQ(ag.problem().upper_bound, both->upperBound());
  const VectorXd x = mot::testing::solveLevel(ag.problem(), 0);
  EXPECT_LT((x - both->upperBound()).norm(), 1e-6);
  const VectorXd xl = mot::testing::solveLevel(as.problem(), 0);
  EXPECT_LT((xl - both->upperBound()).norm(), 1e-6);
}

TEST(Operators, SubConstraintSelectsBoundsAndRows) {
  const int n = 3;
  auto c = box("c", VectorXd::Constant(n, -1.0), VectorXd::Constant(n, 1.0));
  auto sub = c % Rows{1};
  sub->update();
  EXPECT_EQ(sub->upperBound(), (VectorXd(n) << kInf, 1, kInf).finished());
  MatrixXd C = MatrixXd::Identity(2, n);
  auto rows = std::make_shared<constraints::Constant>("rows", C, VectorXd::Zero(2), VectorXd::Ones(2));
  auto sr = rows % Rows{1};
  sr->update();
  ASSERT_EQ(sr->rows(), 1);
  EXPECT_TRUE(sr->A().row(0).isApprox(C.row(1)));
}

TEST(Operators, TaskAsConstraint) {
  const int n = 3;
  auto t = std::make_shared<tasks::Constant>("t", MatrixXd::Identity(n, n), VectorXd::Ones(n));
  auto eq = std::make_shared<tasks::Constant>("eq", MatrixXd::Ones(1, n), VectorXd::Constant(1, 0.0));
  stack::AutoStack as(stack::Stack(t) << eq);  // x1 + x2 + x3 = 0 globally
  ASSERT_EQ(as.problem().global.rows(), 1);
  EXPECT_EQ(as.problem().global.lower[0], 0.0);
  EXPECT_EQ(as.problem().global.upper[0], 0.0);
  const VectorXd x = mot::testing::solveLevel(as.problem(), 0);
  EXPECT_NEAR(x.sum(), 0.0, 1e-6);
  // The task feeding the constraint is updated before the constraint: change b, one update suffices.
  eq->setB(VectorXd::Constant(1, 3.0));
  as.update();
  EXPECT_EQ(as.problem().global.upper[0], 3.0);
}

TEST(Operators, PaperSyntaxBuildsTheHierarchy) {
  const int n = 6;
  std::mt19937 rng(5);
  auto lfoot = randomTask("lfoot", 6, n, rng), rfoot = randomTask("rfoot", 6, n, rng), com = randomTask("com", 3, n, rng);
  auto lwrist = randomTask("lwrist", 6, n, rng), rwrist = randomTask("rwrist", 6, n, rng);
  auto posture = randomTask("posture", n, n, rng);
  auto jl = box("joint_limits", VectorXd::Constant(n, -1), VectorXd::Constant(n, 1));
  auto vl = box("velocity_limits", VectorXd::Constant(n, -2), VectorXd::Constant(n, 0.5));
  auto stack = ((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << jl << vl;
  stack::AutoStack as(stack);
  const auto& p = as.problem();
  ASSERT_EQ(p.levels.size(), 4u);
  EXPECT_EQ(p.levels[0].rows(), 12);
  EXPECT_EQ(p.levels[1].rows(), 3);
  EXPECT_EQ(p.levels[2].rows(), 12);
  EXPECT_EQ(p.levels[3].rows(), n);
  EXPECT_EQ(p.lower_bound, VectorXd::Constant(n, -1));
  EXPECT_EQ(p.upper_bound, VectorXd::Constant(n, 0.5));
  EXPECT_EQ(as.tasksInUpdateOrder().size(), 8u);  // 6 tasks + 2 aggregates, each once
}

TEST(Operators, SizeMismatchThrows) {
  auto a = std::make_shared<tasks::Constant>("a", MatrixXd::Identity(2, 2), VectorXd::Zero(2));
  auto b = std::make_shared<tasks::Constant>("b", MatrixXd::Identity(3, 3), VectorXd::Zero(3));
  EXPECT_THROW(a + b, std::invalid_argument);
  EXPECT_THROW(stack::AutoStack(a / b), std::invalid_argument);
  EXPECT_THROW(a->setWeight(-1.0), std::invalid_argument);
  EXPECT_THROW(a->setWeight(MatrixXd::Identity(3, 3)), std::invalid_argument);
}

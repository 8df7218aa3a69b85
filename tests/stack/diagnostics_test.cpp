// Diagnostics (mot/stack/diagnostics.h): the rows that block a level, by name, and the rows that conflict
// when a level is Infeasible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/knee_conflict.h"
#include "common/test_utils.h"
#include "common/two_rocks_problem.h"
#include "mot/constraints/constant.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/model/model_interface.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/diagnostics.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/force/wrenches.h"
#include "mot/tasks/velocity/postural.h"

namespace {
using mot::solvers::Status;
using mot::stack::AutoStack;

TEST(Diagnostics, AKneeBoundAgainstAnEqualityNamesExactlyThoseRows) {
  // The knee must turn at half its speed limit: 5 times what the limits (at 10 %) allow.
  mot::testing::KneeConflict knee(0.5, 0.1);
  const AutoStack& stack = *knee.stack;
  mot::solvers::Ihqp solver(stack.problem());
  Eigen::VectorXd v;
  const Status status = solver.solve(stack.problem(), v);
  ASSERT_EQ(status, Status::Infeasible);
  const auto report = mot::stack::diagnose(stack, solver, status, v, {"Posture"}, knee.model->vNames());
  ASSERT_EQ(report.size(), 1u);
  EXPECT_EQ(report[0].status, Status::Infeasible);
  EXPECT_EQ(report[0].conflict, (std::vector<std::string>{"KneeEquality[0]", "VelocityLimits[LKneeSag].upper"}))
      << mot::stack::describe(report);
}

TEST(Diagnostics, SaturatedRowsAreNamedWithTheirMultipliers) {
  // The same knee equality within the limits (20 % of v_max, limits at 30 %): solved, and the posture level
  // is blocked by the equality alone.
  mot::testing::KneeConflict knee(0.2, 0.3);
  const AutoStack& stack = *knee.stack;
  const double v_max = knee.v_max;
  mot::solvers::Ihqp solver(stack.problem());
  Eigen::VectorXd v;
  const Status status = solver.solve(stack.problem(), v);
  ASSERT_EQ(status, Status::Optimal);
  const auto report = mot::stack::diagnose(stack, solver, status, v, {"Posture"}, knee.model->vNames());
  ASSERT_EQ(report[0].active.size(), 1u) << mot::stack::describe(report);
  EXPECT_EQ(report[0].active[0].name, "KneeEquality[0]");
  EXPECT_FALSE(report[0].attained);  // the posture wants the knee still
  // ½‖v‖² (+ ½λ‖v‖², λ = 1e-8) pulls back by (1 + λ) v.
  EXPECT_NEAR(std::abs(report[0].active[0].multiplier), 0.2 * v_max, 1e-7 * v_max);
}

TEST(Diagnostics, TwoRocksWithLittleFrictionOnOneSlopeNameTheCone) {
  // Both rocks sloping the same way (45°) with μ = 0.05: gravity cannot be compensated, the CoM level is
  // unattained, and what blocks it is the cones. (On the paper's rocks, sloping towards each other, the feet
  // push against each other and even μ = 0.05 on both attains it.) As a hard constraint the same problem is
  // Infeasible, and the conflict names the cones and the centroidal rows.
  mot::testing::TwoRocksProblem rocks(M_PI / 4, M_PI / 4);
  auto com = std::make_shared<mot::tasks::force::CoM>(rocks.contacts);
  auto cones = std::make_shared<mot::constraints::force::FrictionCones>(rocks.contacts, Eigen::Vector2d(0.05, 0.05),
                                                                        mot::constraints::force::ConeLinearization::PerAxis,
                                                                        0.0, "FrictionCones");
  {
    AutoStack stack(com << cones);
    stack.update();
    mot::solvers::Ihqp solver(stack.problem(), rocks.solverOptions());
    Eigen::VectorXd x;
    const Status status = solver.solve(stack.problem(), x);
    ASSERT_EQ(status, Status::Optimal);
    const auto report = mot::stack::diagnose(stack, solver, status, x, {"CoM"});
    EXPECT_FALSE(report[0].attained);
    bool left = false, right = false;
    for (const auto& row : report[0].active) {
      left |= row.name.rfind("FrictionCones[l_sole]", 0) == 0;
      right |= row.name.rfind("FrictionCones[r_sole]", 0) == 0;
    }
    EXPECT_TRUE(left && right) << mot::stack::describe(report);
    std::printf("%s", mot::stack::describe(report).c_str());
  }
  auto regularization = std::make_shared<mot::tasks::force::Regularization>(rocks.contacts);
  AutoStack stack((mot::stack::Stack(regularization) << cones) << com);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), rocks.solverOptions());
  Eigen::VectorXd x;
  const Status status = solver.solve(stack.problem(), x);
  ASSERT_EQ(status, Status::Infeasible);
  const auto report = mot::stack::diagnose(stack, solver, status, x, {"Regularization"});
  std::printf("%s", mot::stack::describe(report).c_str());
  bool left = false, right = false, centroidal = false;
  for (const auto& name : report[0].conflict) {
    left |= name.rfind("FrictionCones[l_sole]", 0) == 0;
    right |= name.rfind("FrictionCones[r_sole]", 0) == 0;
    centroidal |= name.rfind("constraint(" + com->name() + ")", 0) == 0;  // the task as a constraint
  }
  EXPECT_TRUE(left && right) << mot::stack::describe(report);
  EXPECT_TRUE(centroidal) << mot::stack::describe(report);
}

}  // namespace

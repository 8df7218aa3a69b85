// The paper's two problems written as YAML (examples/*.yaml) build the same problems as the C++ programs
// (examples/squat_paper.cpp, examples/two_rocks.cpp): same solutions to 1e-12. Plus the stack expression grammar.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "common/test_utils.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/io/problem_file.h"
#include "mot/io/stack_expression.h"
#include "mot/solvers/ehqp.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/velocity/cartesian.h"
#include "common/squat_problem.h"
#include "common/two_rocks_problem.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/postural.h"

namespace {

const std::string kExamples = std::string(MOT_SOURCE_DIR) + "/examples/";

// examples/squat_paper.cpp's problem, built in C++ (tests/common/squat_problem.h).
using CppSquat = mot::testing::SquatProblem;

template <class Solver>
void expectSquatMatches(const std::string& type) {
  CppSquat cpp;
  mot::io::LoadOverrides overrides;
  overrides.solver = type;
  auto yaml = mot::io::loadProblem(kExamples + "squat_paper.yaml", overrides);
  ASSERT_EQ(yaml.model().nq(), cpp.model->nq());
  EXPECT_EQ(yaml.initialConfiguration(), cpp.model->getJointPosition());
  ASSERT_EQ(yaml.autoStack().levels(), 4);
  EXPECT_EQ(yaml.levelLabels(), (std::vector<std::string>{"LFoot + RFoot", "CoM", "LWrist + RWrist", "Posture"}));
  Solver solver(cpp.stack->problem());

  std::mt19937 rng(7);
  Eigen::VectorXd x_yaml, x_cpp;
  int nontrivial = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = mot::testing::randomConfiguration(*cpp.model, rng);
    for (int i = 7; i < q.size(); ++i) ASSERT_TRUE(q[i] >= cpp.model->qMin()[i] && q[i] <= cpp.model->qMax()[i]);
    yaml.model().setJointPosition(q);
    yaml.update();
    const auto status_yaml = yaml.solve(x_yaml);
    cpp.model->setJointPosition(q);
    cpp.model->update();
    cpp.stack->update();
    const auto status_cpp = solver.solve(cpp.stack->problem(), x_cpp);
    // Whatever the solver reports, both sides must report it, with the same vector (an iHQP that fails keeps
    // its last good solution: equal too).
    ASSERT_EQ(status_yaml, status_cpp) << "trial " << trial;
    ASSERT_EQ(x_yaml.size(), x_cpp.size());
    if (status_cpp != mot::solvers::Status::Optimal) {
      std::printf("  trial %d: both solvers return %s\n", trial, mot::solvers::toString(status_cpp));
      continue;
    }
    ASSERT_EQ(x_yaml.size(), 35);
    EXPECT_LE((x_yaml - x_cpp).lpNorm<Eigen::Infinity>(), 1e-12) << "trial " << trial;
    if (x_cpp.norm() > 1e-2) ++nontrivial;
    // The very same matrices, too.
    for (int l = 0; l < 4; ++l) {
      EXPECT_LE((yaml.problem().levels[l].A - cpp.stack->problem().levels[l].A).lpNorm<Eigen::Infinity>(), 1e-12);
      EXPECT_LE((yaml.problem().levels[l].b - cpp.stack->problem().levels[l].b).lpNorm<Eigen::Infinity>(), 1e-12);
    }
  }
  // Random configurations are far from the references: real motions, solved at (nearly) every trial.
  EXPECT_GE(nontrivial, 15);
}

TEST(YamlEquivalence, SquatIhqpMatchesCppAt20RandomConfigurations) {
  expectSquatMatches<mot::solvers::Ihqp>("iHQP");
}

TEST(YamlEquivalence, SquatEhqpMatchesCppAt20RandomConfigurations) {
  expectSquatMatches<mot::solvers::Ehqp>("eHQP");
}

TEST(YamlEquivalence, SquatRampReproducesTheMinimumJerkReference) {
  auto p = mot::io::loadProblem(kExamples + "squat_paper.yaml");
  ASSERT_EQ(p.run().cycles(), 5001);
  auto com = std::dynamic_pointer_cast<mot::tasks::velocity::CoM>(p.task("CoM"));
  ASSERT_TRUE(com);
  const Eigen::Vector3d c0 = com->reference();
  for (const double t : {0.0, 1.0, 2.0, 3.3, 4.0, 4.5}) {
    p.setTime(t);
    const double s = std::min(t / 4.0, 1.0);
    const double depth = 0.2 * (10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s);
    const double rate = t < 4.0 ? 0.2 * (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / 4.0 : 0.0;
    EXPECT_NEAR(com->reference().z(), c0.z() - depth, 1e-15) << t;
    EXPECT_NEAR(com->referenceVelocity().z(), -rate, 1e-15) << t;
    EXPECT_EQ(com->reference().x(), c0.x());
  }
  p.setTime(2.0);
  EXPECT_NEAR(com->reference().z(), c0.z() - 0.1, 1e-15);  // half way
  EXPECT_NEAR(com->referenceVelocity().z(), -0.2 * 30.0 / 16.0 / 4.0, 1e-15);
}

// examples/two_rocks.cpp's iHQP problem.
TEST(YamlEquivalence, TwoRocksWrenchesMatchCpp) {
  mot::testing::TwoRocksProblem rocks;
  auto& model = rocks.model;
  const Eigen::VectorXd q = model->getJointPosition();
  using namespace mot::constraints::force;
  const auto& contacts = *rocks.contacts;
  auto com = std::make_shared<mot::tasks::force::CoM>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, 0.5, ConeLinearization::PerAxis);
  auto limits = std::make_shared<WrenchLimits>(rocks.contacts, 300.0);
  mot::stack::AutoStack stack(com << (cones + limits));
  stack.update();
  mot::solvers::Ihqp ihqp(stack.problem(), mot::testing::TwoRocksProblem::solverOptions());
  Eigen::VectorXd x_cpp;
  ASSERT_EQ(ihqp.solve(stack.problem(), x_cpp), mot::solvers::Status::Optimal);

  auto yaml = mot::io::loadProblem(kExamples + "two_rocks.yaml");
  ASSERT_TRUE(yaml.isForceProblem());
  EXPECT_EQ(yaml.initialConfiguration(), q);
  yaml.update();
  Eigen::VectorXd x_yaml;
  ASSERT_EQ(yaml.solve(x_yaml), mot::solvers::Status::Optimal);
  ASSERT_EQ(x_yaml.size(), 12);
  EXPECT_LE((x_yaml - x_cpp).lpNorm<Eigen::Infinity>(), 1e-12);
  // The physics: Σ f_z = m g, and the forces tilt into the cones (|f_y local| = μ f_z local, per axis).
  EXPECT_NEAR(x_yaml[2] + x_yaml[8], model->getMass() * 9.81, 1e-6);
  for (int i = 0; i < 2; ++i) {  // inside the per-axis cones
    const Eigen::VectorXd local = yaml.contacts()->localWrench(x_yaml, i);
    EXPECT_LE(std::abs(local[0]), 0.5 * local[2] + 1e-6);
    EXPECT_LE(std::abs(local[1]), 0.5 * local[2] + 1e-6);
  }

  // Without cones, eHQP (the C++ program's second half) via the overrides.
  mot::io::LoadOverrides overrides;
  overrides.solver = "eHQP";
  overrides.stack = "CoM";
  auto vertical = mot::io::loadProblem(kExamples + "two_rocks.yaml", overrides);
  vertical.update();
  mot::stack::AutoStack without_cones{mot::stack::Stack(com)};
  without_cones.update();
  mot::solvers::Ehqp ehqp(without_cones.problem());
  Eigen::VectorXd e_cpp, e_yaml;
  ASSERT_EQ(ehqp.solve(without_cones.problem(), e_cpp), mot::solvers::Status::Optimal);
  ASSERT_EQ(vertical.solve(e_yaml), mot::solvers::Status::Optimal);
  EXPECT_LE((e_yaml - e_cpp).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(StackExpression, PrecedenceAndAssociativity) {
  using mot::io::parseStackExpression;
  EXPECT_EQ(parseStackExpression("A + B / C << D << E")->toString(), "((((A + B) / C) << D) << E)");
  EXPECT_EQ(parseStackExpression("0.5 * A + B / C")->toString(), "((0.5 * A + B) / C)");
  EXPECT_EQ(parseStackExpression("A / B / C")->toString(), "((A / B) / C)");
  EXPECT_EQ(parseStackExpression("A << C1 + C2")->toString(), "(A << (C1 + C2))");
  EXPECT_EQ(parseStackExpression("A / (B << C)")->toString(), "(A / (B << C))");
  EXPECT_EQ(parseStackExpression("1e-3 * A")->toString(), "0.001 * A");
  for (const char* bad : {"", "A +", "(A", "A)", "A // B", "A < B", "2 A", "A & B", "()"})
    EXPECT_THROW(parseStackExpression(bad), mot::io::ExpressionError) << bad;
  try {
    parseStackExpression("A + (B / ");
  } catch (const mot::io::ExpressionError& e) {
    EXPECT_EQ(e.column(), 10);
  }
}

TEST(StackExpression, LocalAndGlobalConstraintsAsInCpp) {
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  model->update();
  mot::io::StackSymbols s;
  auto a = std::make_shared<mot::tasks::velocity::CoM>(model);
  auto b = std::make_shared<mot::tasks::velocity::Postural>(model);
  auto c = std::make_shared<mot::constraints::velocity::VelocityLimits>(model);
  s.tasks = {{"A", a}, {"B", b}};
  s.constraints = {{"C", c}};
  const auto global = mot::io::buildStack("A / B << C", s);
  ASSERT_EQ(global.levels().size(), 2u);
  EXPECT_EQ(global.globalConstraints().size(), 1u);
  EXPECT_TRUE(global.levels()[0].constraints.empty());
  const auto local = mot::io::buildStack("A / (B << C)", s);
  EXPECT_TRUE(local.globalConstraints().empty());
  ASSERT_EQ(local.levels()[1].constraints.size(), 1u);
  EXPECT_EQ(local.levels()[1].constraints[0], c);
  const auto as_constraint = mot::io::buildStack("B << A", s);  // a task on the right: an equality
  ASSERT_EQ(as_constraint.levels().size(), 1u);
  ASSERT_EQ(as_constraint.levels()[0].constraints.size(), 1u);
  EXPECT_TRUE(std::dynamic_pointer_cast<mot::constraints::TaskToConstraint>(as_constraint.levels()[0].constraints[0]));
  const auto weighted = mot::io::buildStack("A + 0.25 * B", s);
  ASSERT_EQ(weighted.levels()[0].task->children().size(), 2u);
  EXPECT_EQ(weighted.levels()[0].task->children()[0], a);
  EXPECT_EQ(weighted.levels()[0].task->children()[1]->userWeight()(0, 0), 0.25);
  EXPECT_THROW(mot::io::buildStack("A + C", s), mot::io::ExpressionError);
  EXPECT_THROW(mot::io::buildStack("C", s), mot::io::ExpressionError);
  EXPECT_THROW(mot::io::buildStack("A << (A / B)", s), mot::io::ExpressionError);
}

}  // namespace

// Deep or long input is refused by name instead of exhausting the stack (a regression: 100,000 nested
// parentheses made the recursive parser overflow and crash).
TEST(StackExpression, DepthAndLengthLimitsAreNamed) {
  using mot::io::ExpressionError;
  using mot::io::parseStackExpression;
  auto nested = [](int depth) { return std::string(static_cast<std::size_t>(depth), '(') + "A" + std::string(static_cast<std::size_t>(depth), ')'); };
  EXPECT_EQ(parseStackExpression(nested(150))->toString(), "A");
  for (int depth : {201, 1000, 100000}) {
    try {
      parseStackExpression(nested(depth));
      FAIL() << depth;
    } catch (const ExpressionError& e) {
      const std::string what = e.what();
      EXPECT_TRUE(what.find("nested deeper than 200 levels") != std::string::npos ||
                  what.find("longer than 4000 names and operators") != std::string::npos)
          << what;
    }
  }
  std::string weights;
  for (int k = 0; k < 300; ++k) weights += "2 * ";
  EXPECT_THROW(parseStackExpression(weights + "A"), ExpressionError);
  std::string chain = "A";
  for (int k = 0; k < 3000; ++k) chain += " + A";
  EXPECT_THROW(parseStackExpression(chain), ExpressionError);  // 6001 tokens
  std::string fine = "A";
  for (int k = 0; k < 1000; ++k) fine += " + A";
  EXPECT_NO_THROW(parseStackExpression(fine));
}

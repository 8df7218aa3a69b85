// The one solver interface (mot/solvers/hierarchical_solver.h) and its typed choice (make_solver.h): the options'
// type picks the solver, a solver through the interface gives bit for bit what the concrete type gives, and the
// per-level reports mean the same for both solvers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <stdexcept>

#include "mot/solvers/make_solver.h"

namespace {
using mot::solvers::EhqpOptions;
using mot::solvers::HierarchicalSolver;
using mot::solvers::IhqpOptions;
using mot::solvers::Problem;
using mot::solvers::Status;

// Two levels on three variables: x0 + x1 + x2 = 3 above, x = (5, 0, 0) below; the bound x0 ≤ 2 binds iHQP's
// second level (eHQP ignores bounds).
Problem twoLevels() {
  Problem p;
  p.n = 3;
  p.levels.resize(2);
  p.levels[0].resize(1, 3);
  p.levels[0].A << 1, 1, 1;
  p.levels[0].b << 3;
  p.levels[1].resize(3, 3);
  p.levels[1].A.setIdentity();
  p.levels[1].b << 5, 0, 0;
  p.global.resize(0, 3);
  p.lower_bound = Eigen::VectorXd::Constant(3, -10.0);
  p.upper_bound = Eigen::VectorXd::Constant(3, 10.0);
  p.upper_bound[0] = 2.0;
  return p;
}

TEST(MakeSolver, TheOptionsTypeChoosesTheSolver) {
  const Problem p = twoLevels();
  auto i = mot::solvers::makeSolver(p, IhqpOptions{});
  auto e = mot::solvers::makeSolver(p, EhqpOptions{});
  EXPECT_STREQ(i->name(), "iHQP");
  EXPECT_STREQ(e->name(), "eHQP");
  EXPECT_NE(dynamic_cast<mot::solvers::Ihqp*>(i.get()), nullptr);
  EXPECT_NE(dynamic_cast<mot::solvers::Ehqp*>(e.get()), nullptr);
  EXPECT_STREQ(mot::solvers::solverName(EhqpOptions{}), "eHQP");
  EXPECT_STREQ(mot::solvers::makeSolver(p)->name(), "iHQP");  // the default
  // The options given are the ones used.
  IhqpOptions o;
  o.regularization = 1e-6;
  auto tuned = mot::solvers::makeSolver(p, o);
  EXPECT_EQ(static_cast<mot::solvers::Ihqp&>(*tuned).options().regularization, 1e-6);
}

TEST(MakeSolver, ThroughTheInterfaceEqualsTheConcreteSolver) {
  const Problem p = twoLevels();
  for (const mot::solvers::SolverOptions& options : {mot::solvers::SolverOptions{IhqpOptions{}}, mot::solvers::SolverOptions{EhqpOptions{}}}) {
    auto generic = mot::solvers::makeSolver(p, options);
    Eigen::VectorXd x_generic, x_concrete;
    ASSERT_EQ(generic->solve(p, x_generic), Status::Optimal);
    Status concrete = Status::InvalidProblem;
    if (options.index() == 0) {
      mot::solvers::Ihqp s(p, std::get<IhqpOptions>(options));
      concrete = s.solve(p, x_concrete);
    } else {
      mot::solvers::Ehqp s(p, std::get<EhqpOptions>(options));
      concrete = s.solve(p, x_concrete);
    }
    ASSERT_EQ(concrete, Status::Optimal);
    EXPECT_EQ(x_generic, x_concrete) << generic->name();
    EXPECT_EQ(generic->solution(), x_generic);
    // The first level holds for both: Σx = 3 (iHQP's λ = 1e-8 moves it by 3λ at most).
    EXPECT_NEAR(x_generic.sum(), 3.0, 5e-8) << generic->name();
  }
}

TEST(MakeSolver, PerLevelReportsMeanTheSameForBothSolvers) {
  const Problem p = twoLevels();
  auto i = mot::solvers::makeSolver(p, IhqpOptions{});
  auto e = mot::solvers::makeSolver(p, EhqpOptions{});
  Eigen::VectorXd xi, xe;
  ASSERT_EQ(i->solve(p, xi), Status::Optimal);
  ASSERT_EQ(e->solve(p, xe), Status::Optimal);
  // iHQP: x0 at its bound 2, the rest of Σx = 3 split evenly (min ‖x − (5,0,0)‖ with x0 = 2: x1 = x2 = 0.5).
  EXPECT_NEAR(xi[0], 2.0, 1e-7);
  EXPECT_NEAR(xi[1], 0.5, 1e-7);
  EXPECT_NEAR(xi[2], 0.5, 1e-7);
  // eHQP ignores the bound: the projection of (5,0,0) on Σx = 3 is (5,0,0) − (2/3)(1,1,1).
  EXPECT_NEAR(xe[0], 13.0 / 3.0, 1e-12);
  EXPECT_NEAR(xe[1], -2.0 / 3.0, 1e-12);
  for (HierarchicalSolver* s : {i.get(), e.get()}) {
    EXPECT_EQ(s->failedLevel(), -1) << s->name();
    EXPECT_TRUE(s->levelSolved(0)) << s->name();
    EXPECT_TRUE(s->levelSolved(1)) << s->name();
    ASSERT_EQ(s->freedom().size(), 2u) << s->name();
    EXPECT_EQ(s->freedom()[0], 2) << s->name();  // (the last level's is iHQP's own business: see ihqp.h)
    EXPECT_EQ(s->levelStart(), s->solution()) << s->name();
  }
  // Multipliers: iHQP's second level pushes on x0's upper bound (the cost wants x0 = 5 > 2); eHQP has none.
  ASSERT_TRUE(i->hasMultipliers());
  Eigen::VectorXd rows(i->levelMultiplierRows(1)), bounds(3);
  ASSERT_TRUE(i->levelMultipliers(1, rows, bounds));
  EXPECT_GT(bounds[0], 0.0);
  EXPECT_EQ(bounds[1], 0.0);
  EXPECT_FALSE(e->hasMultipliers());
  EXPECT_FALSE(e->levelMultipliers(1, rows, bounds));
}

TEST(MakeSolver, AFailedSolveIsReportedAlikeAndKeepsTheLastGoodSolution) {
  Problem p = twoLevels();
  for (const mot::solvers::SolverOptions& options : {mot::solvers::SolverOptions{IhqpOptions{}}, mot::solvers::SolverOptions{EhqpOptions{}}}) {
    auto s = mot::solvers::makeSolver(p, options);
    // Before any solve nothing is solved.
    EXPECT_FALSE(s->levelSolved(0)) << s->name();
    Eigen::VectorXd x;
    ASSERT_EQ(s->solve(p, x), Status::Optimal);
    const Eigen::VectorXd good = x;
    Problem bad = p;
    bad.levels[1].b[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(s->solve(bad, x), Status::InvalidProblem) << s->name();
    EXPECT_EQ(x, good) << s->name();
    EXPECT_EQ(s->solution(), good) << s->name();
    EXPECT_EQ(s->failedLevel(), -1) << s->name();  // not a level's failure
    EXPECT_FALSE(s->levelSolved(1)) << s->name();
    // Another shape: InvalidProblem too.
    Problem other = p;
    other.levels.pop_back();
    EXPECT_EQ(s->solve(other, x), Status::InvalidProblem) << s->name();
  }
}

TEST(MakeSolver, AnUnknownSolverNameIsNamedWithTheKnownOnes) {
  EXPECT_EQ(mot::solvers::solverNames(), (std::vector<std::string>{"iHQP", "eHQP"}));
  EXPECT_EQ(mot::solvers::defaultSolverOptions("eHQP").index(), 1u);
  try {
    (void)mot::solvers::defaultSolverOptions("iHPQ");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("iHPQ"), std::string::npos) << what;
    EXPECT_NE(what.find("iHQP"), std::string::npos) << what;
  }
}

}  // namespace

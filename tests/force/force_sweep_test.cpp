// The two rocks swept over slope (15°–60°) and friction (μ 0.3–0.8), both cone linearisations, at the
// example's λ = 1e-12: every Optimal answer is certified (centroidal task at its optimum, cones and limits
// within 1e-9 N), and each problem written in mirrored variables gives the mirrored answer.
//
// The mirror: COMAN's model is not exactly left/right symmetric (its CoM sits off the sagittal plane), so
// the physical mirror image of a scene is not the same problem. What the solver must respect is the
// symmetry itself: the problem written in the mirrored variables x = S x' (the feet swapped, y and the
// torques about x and z negated) has the mirrored answer x' = S x, to 1e-9 relative. An ill-conditioned
// tie-breaker is what breaks it (the issue saw 0.07 N between the feet).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "common/hierarchy_reference.h"
#include "common/two_rocks_problem.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/force/com.h"

namespace {

using mot::constraints::force::ConeLinearization;
using mot::constraints::force::FrictionCones;
using mot::constraints::force::WrenchLimits;
using mot::solvers::Status;
using mot::stack::AutoStack;
using Rocks = mot::testing::TwoRocksProblem;

struct Answer {
  Status status;
  Eigen::VectorXd x;
  double violation;  // the largest violation of any row or bound of the problem, in newtons (absolute)
  mot::testing::Certificate certificate;
};

double violation(const mot::solvers::Problem& p, const Eigen::VectorXd& x) {
  double worst = 0;
  auto rows = [&](const mot::solvers::LinearConstraints& c) {
    if (c.rows() == 0) return;
    const Eigen::VectorXd s = c.C * x;
    for (int i = 0; i < c.rows(); ++i) worst = std::max({worst, c.lower[i] - s[i], s[i] - c.upper[i]});
  };
  rows(p.global);
  for (const auto& L : p.levels) rows(L.constraints);
  for (Eigen::Index i = 0; i < p.lower_bound.size(); ++i)
    worst = std::max({worst, p.lower_bound[i] - x[i], x[i] - p.upper_bound[i]});
  return worst;
}

// S: x = S x' swaps the two feet's wrenches and negates f_y, τ_x, τ_z (an involution: S = S⁻¹ = Sᵀ).
Eigen::MatrixXd mirrorMap() {
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(12, 12);
  const double flip[6] = {1, -1, 1, -1, 1, -1};
  for (int i = 0; i < 6; ++i) {
    S(i, 6 + i) = flip[i];
    S(6 + i, i) = flip[i];
  }
  return S;
}

// The same problem in the variables x' (x = S x'): every row's C becomes C S, bounds follow their signs.
mot::solvers::Problem mirrored(const mot::solvers::Problem& p, const Eigen::MatrixXd& S) {
  mot::solvers::Problem q = p;
  for (auto& L : q.levels) {
    L.A = L.A * S;
    if (L.c.size() > 0) L.c = S.transpose() * L.c;
    if (L.constraints.rows() > 0) L.constraints.C = L.constraints.C * S;
  }
  if (q.global.rows() > 0) q.global.C = q.global.C * S;
  if (p.lower_bound.size() > 0) {
    // x'_j = Σ_i S_ij x_i: one nonzero per column, ±1.
    for (int j = 0; j < 12; ++j) {
      Eigen::Index i;
      S.col(j).cwiseAbs().maxCoeff(&i);
      const double sign = S(i, j);
      q.lower_bound[j] = sign > 0 ? p.lower_bound[i] : -p.upper_bound[i];
      q.upper_bound[j] = sign > 0 ? p.upper_bound[i] : -p.lower_bound[i];
    }
  }
  return q;
}

Answer solveRocks(double slope, double mu, ConeLinearization cone, Eigen::VectorXd* mirror_answer) {
  Rocks rocks(slope, -slope);
  auto com = std::make_shared<mot::tasks::force::CoM>(rocks.contacts);
  auto cones = std::make_shared<FrictionCones>(rocks.contacts, mu, cone);
  auto limits = std::make_shared<WrenchLimits>(rocks.contacts, 300.0);
  AutoStack stack(com << (cones + limits));
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), Rocks::solverOptions());
  Answer a;
  a.status = solver.solve(stack.problem(), a.x);
  if (a.status == Status::Optimal) {
    a.violation = violation(stack.problem(), a.x);
    a.certificate = mot::testing::certify(stack.problem(), a.x);
  }
  const Eigen::MatrixXd S = mirrorMap();
  const mot::solvers::Problem q = mirrored(stack.problem(), S);
  mot::solvers::Ihqp mirror_solver(q, Rocks::solverOptions());
  Eigen::VectorXd x;
  EXPECT_EQ(mirror_solver.solve(q, x), a.status);
  *mirror_answer = S * x;  // back in the original variables
  return a;
}

TEST(ForceSweep, EveryOptimalAnswerIsFeasibleAndOptimal) {
  double worst_violation = 0, worst_drop = 0, worst_mirror = 0;
  int optimal = 0, total = 0;
  for (ConeLinearization cone : {ConeLinearization::PerAxis, ConeLinearization::Inscribed})
    for (double deg = 15; deg <= 60 + 1e-9; deg += 5)
      for (double mu = 0.3; mu <= 0.8 + 1e-9; mu += 0.1) {
        ++total;
        const double slope = deg * M_PI / 180;
        Eigen::VectorXd mirror;
        const Answer a = solveRocks(slope, mu, cone, &mirror);
        if (a.status != Status::Optimal) continue;
        ++optimal;
        worst_violation = std::max(worst_violation, a.violation);
        worst_drop = std::max(worst_drop, a.certificate.improvement[0] / std::max(1.0, a.certificate.value[0]));
        const double mirror_error = (mirror - a.x).cwiseAbs().maxCoeff() / a.x.cwiseAbs().maxCoeff();
        worst_mirror = std::max(worst_mirror, mirror_error);
        EXPECT_LT(mirror_error, 1e-9) << deg << "° μ " << mu << " cone " << int(cone);
        EXPECT_LT(a.certificate.improvement[0], 1e-9 * std::max(1.0, a.certificate.value[0]));
        EXPECT_LT(a.violation, 1e-9) << deg << "° μ " << mu << " cone " << int(cone);
      }
  std::printf("force sweep: %d of %d Optimal; worst violation %.3g N, worst relative drop %.3g, worst mirror %.3g\n",
              optimal, total, worst_violation, worst_drop, worst_mirror);
}

}  // namespace

// "Optimal" at heavily saturated states (issue 10's iHQP case): COMAN with the founding paper's stack,
// ((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits, at random states
// with many joints near their limits and random gains and references, so that many bounds are active.
// Every Optimal answer is certified from the answer itself by two referees that share no code with the
// solver (tests/common/hierarchy_reference.h), with the levels above held exactly at x's values (x + Z y,
// Z from an SVD), every bound and row holding to 1e-9:
//  - ALGLIB finds no step that lowers a level's value by more than 1e-5 (relative);
//  - or the exact first-order referee (long double, Lawson–Hanson NNLS on the sides active at x) finds a
//    KKT certificate: the gradient is a nonnegative combination of the active normals, to 1e-10.
// Measured (seed 2026, 10,000 states, 9,993 with >= 20 active bounds): ALGLIB flags the wrists' level of
// 4 states (2e-4 to 4.4e-4 of its value), by steps that leave the constraints by 1.5e-8 to 5e-8; the exact
// referee certifies all 4 (KKT residuals below 1e-13). These states have more active bounds than freedom:
// ALGLIB's interior point stops outside, where a nearly feasible step is not near a feasible one. The
// referee is shown to tell wrong answers: the same answers judged with their bounds widened fail it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "common/hierarchy_reference.h"
#include "common/squat_problem.h"
#include "common/test_utils.h"
#include "mot/solvers/ihqp.h"

namespace {

using mot::solvers::Ihqp;
using mot::solvers::Status;

int activeBounds(const mot::solvers::Problem& p, const Eigen::VectorXd& x) {
  int active = 0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double tol = 1e-9 * std::max(1.0, std::abs(x[i]));
    if (p.lower_bound.size() && std::abs(x[i] - p.lower_bound[i]) <= tol) ++active;
    if (p.upper_bound.size() && std::abs(x[i] - p.upper_bound[i]) <= tol) ++active;
  }
  const Eigen::VectorXd Cx = p.global.C * x;
  for (Eigen::Index r = 0; r < Cx.size(); ++r)
    if (std::abs(Cx[r] - p.global.lower[r]) <= 1e-9 * std::max(1.0, std::abs(Cx[r])) ||
        std::abs(Cx[r] - p.global.upper[r]) <= 1e-9 * std::max(1.0, std::abs(Cx[r])))
      ++active;
  return active;
}

}  // namespace

TEST(SaturatedStates, OptimalAnswersAreCertifiedByIndependentReferees) {
  mot::testing::SquatProblem squat;
  auto& model = *squat.model;
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(0, 1);
#if defined(__SANITIZE_ADDRESS__)
  const int states = 1000;  // the sanitized build is ~5x slower
#else
  const int states = 10000;  // issue 10's count
#endif
  int saturated = 0, optimal = 0, certified = 0, wrong = 0, infeasible = 0, reference_failed = 0;
  double worst = 0, worst_violation = 0, worst_kkt = 0;
  int settled = 0, referee_checked = 0, referee_caught = 0;
  // A level is optimal when no step that keeps the levels above lowers its value by more than this,
  // relative to max(1, value): ALGLIB's IPM is accurate to about 1e-6 of the values here.
  constexpr double kTolerance = 1e-5;
  // The exact referee's KKT residual (relative to the gradient) below which a level is optimal: the
  // flagged levels read 1e-13 and less; the same answers with their bounds widened read 1e-3 and more.
  constexpr double kKktTolerance = 1e-10;
  for (int s = 0; s < states; ++s) {
    // Joints near a limit (within 2 % of the range) half the time, anywhere otherwise.
    Eigen::VectorXd q = squat.q0;
    for (int i = 7; i < model.nq(); ++i) {
      const double lo = model.qMin()[i], hi = model.qMax()[i], range = hi - lo;
      const double at = u(rng) < 0.5 ? (u(rng) < 0.5 ? lo + 0.02 * range * u(rng) : hi - 0.02 * range * u(rng))
                                     : lo + range * u(rng);
      q[i] = at;
    }
    // Random gains, references a few cm away.
    for (auto* t : {squat.lfoot.get(), squat.rfoot.get(), squat.lwrist.get(), squat.rwrist.get()}) t->setLambda(1 + 99 * u(rng));
    squat.com->setLambda(1 + 99 * u(rng));
    squat.posture->setLambda(0.5 + 20 * u(rng));
    model.setJointPosition(q);
    model.update();
    Eigen::Vector3d c;
    model.getCOM(c);
    squat.com->setReference(c + 0.05 * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
    for (auto* t : {squat.lwrist.get(), squat.rwrist.get()}) {
      Eigen::Isometry3d T = t->pose();
      T.translation() += 0.1 * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      t->setReference(T);
    }
    squat.update(q);
    const auto& p = squat.stack->problem();
    Ihqp solver(p);
    Eigen::VectorXd x;
    const Status status = solver.solve(p, x);
    if (status != Status::Optimal) {
      ++infeasible;
      continue;
    }
    ++optimal;
    if (activeBounds(p, x) < 20) continue;
    ++saturated;
    const auto cert = mot::testing::certify(p, x);
    if (!cert.solved) {
      ++reference_failed;
      continue;
    }
    bool ok = cert.violation <= 1e-9;
    worst_violation = std::max(worst_violation, cert.violation);
    for (std::size_t i = 0; i < p.levels.size(); ++i) {
      const double drop = cert.improvement[i] / std::max(1.0, std::abs(cert.value[i]));
      worst = std::max(worst, drop);
      worst_kkt = std::max(worst_kkt, cert.kkt_residual[i]);
      // ALGLIB finds no drop, or the exact referee's KKT certificate holds (ALGLIB's drops then come
      // from steps outside the constraints).
      const bool level_ok = drop < kTolerance || cert.kkt_residual[i] <= kKktTolerance;
      if (level_ok && drop >= kTolerance) ++settled;
      ok = ok && level_ok;
      if (std::getenv("MOT_DEBUG") && drop >= 0.1 * kTolerance)
        std::printf("state %d level %zu: value %.6g, a step keeping the levels above lowers it by %.3g (step %.3g, violating by %.3g); exact: KKT residual %.3g, feasible drop %.3g\n",
                    s, i, cert.value[i], cert.improvement[i], cert.step[i], cert.step_violation[i], cert.kkt_residual[i], cert.exact_improvement[i]);
    }
    ++(ok ? certified : wrong);
    // The referee must see a wrong answer: the same x judged with the bounds that held it 1 rad wider.
    if (s % 100 == 0) {
      auto moved = p;
      moved.lower_bound.array() -= 1.0;
      moved.upper_bound.array() += 1.0;
      const auto c = mot::testing::certify(moved, x);
      ++referee_checked;
      referee_caught += c.kkt_residual[2] > 1e3 * kKktTolerance && c.exact_improvement[2] > 0.0;
    }
  }
  std::printf("%d states: %d Optimal (%d not), %d with >= 20 active bounds, %d certified (%d levels by the exact referee "
              "alone), %d NOT, %d inconclusive; worst ALGLIB drop %.3g (relative), worst KKT residual %.3g, worst "
              "violation %.3g; answers with widened bounds failed by the referee: %d of %d\n",
              states, optimal, infeasible, saturated, certified, settled, wrong, reference_failed, worst, worst_kkt,
              worst_violation, referee_caught, referee_checked);
  EXPECT_GT(saturated, states * 9 / 10);
  EXPECT_EQ(reference_failed, 0);
  EXPECT_LE(worst_violation, 1e-9);
  EXPECT_EQ(wrong, 0);
  EXPECT_GE(referee_caught, referee_checked * 9 / 10) << "the referee must tell a wrong answer";
}

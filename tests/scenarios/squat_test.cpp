// The founding paper's squat (COMAN, floating base, 1 kHz): under iHQP no joint ever leaves its limits and
// the feet stay put; under eHQP (which ignores inequalities) the CoM is tracked and the knee passes its limit.
#include <gtest/gtest.h>

#include "common/squat_problem.h"
#include "mot/solvers/ehqp.h"
#include "mot/io/run.h"
#include "mot/solvers/ihqp.h"

namespace {

using mot::testing::SquatProblem;

struct Trace {
  double max_limit_violation = 0;  // of any joint, over every cycle (rad)
  double max_knee = -1e9;
  double max_com_error = 0;        // |c_ref − c| over the run (m)
  double final_com_error = 0;
  double max_foot_drift = 0;       // of l_sole from its start (m)
  int failures = 0;
};

template <class Solver>
Trace runSquat(double duration = 5.0) {
  SquatProblem p;
  Solver solver(p.stack->problem());
  Eigen::VectorXd q = p.q0, v = Eigen::VectorXd::Zero(p.model->nv());
  const int knee = p.model->jointIndexQ("LKneeSag");
  const Eigen::Vector3d foot0 = p.lfoot->reference().translation();
  Trace trace;
  for (int k = 0; k <= static_cast<int>(duration / SquatProblem::kDt); ++k) {
    p.setTime(k * SquatProblem::kDt);
    p.update(q);
    for (int i = 7; i < p.model->nq(); ++i)
      trace.max_limit_violation =
          std::max({trace.max_limit_violation, q[i] - p.model->qMax()[i], p.model->qMin()[i] - q[i]});
    trace.max_knee = std::max(trace.max_knee, q[knee]);
    trace.max_com_error = std::max(trace.max_com_error, p.com->error().norm());
    trace.final_com_error = p.com->error().norm();
    trace.max_foot_drift = std::max(trace.max_foot_drift, (p.lfoot->pose().translation() - foot0).norm());
    if (solver.solve(p.stack->problem(), v) != mot::solvers::Status::Optimal) ++trace.failures;
    p.model->integrate(q, v, SquatProblem::kDt, q);
  }
  return trace;
}

TEST(Squat, IhqpKeepsEveryJointInsideItsLimits) {
  const Trace t = runSquat<mot::solvers::Ihqp>();
  EXPECT_EQ(t.failures, 0);
  EXPECT_LE(t.max_limit_violation, 1e-9);          // every joint, every cycle
  SquatProblem p;
  const double knee_max = p.model->qMax()[p.model->jointIndexQ("LKneeSag")];
  EXPECT_GT(t.max_knee, knee_max - 1e-6);          // the knee does reach its limit ...
  EXPECT_GT(t.max_com_error, 0.01);                // ... and the CoM pays for it (15 mm behind at worst)
  EXPECT_LT(t.max_foot_drift, 1e-3);               // the feet (level 1) stay put
}

TEST(Squat, EhqpTracksTheComButPassesTheKneeLimit) {
  const Trace t = runSquat<mot::solvers::Ehqp>();
  EXPECT_EQ(t.failures, 0);
  SquatProblem p;
  const double knee_max = p.model->qMax()[p.model->jointIndexQ("LKneeSag")];
  EXPECT_GT(t.max_knee, knee_max + 0.05);          // the paper's point
  EXPECT_LT(t.max_com_error, 1e-5);                // while the CoM is tracked all along
  EXPECT_LT(t.max_foot_drift, 1e-3);
}

}  // namespace

// The robot stack (examples/squat.yaml) in mot run's closed loop: smooth (|Δv| ≤ a_max·dt, no two-cycle
// alternation), every joint inside its limits, the wrists within 1 cm, every cycle Optimal.
TEST(Squat, RobotStackIsSmoothAndSafeInTheKinematicLoop) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/squat.yaml");
  const auto r = mot::io::runClosedLoop(p);
  EXPECT_EQ(r.status_counts[0], r.cycles);
  EXPECT_EQ(r.fallbacks, 0);
  EXPECT_LE(r.smoothness.maxDv().maxCoeff(), 20.0 * p.run().dt + 1e-9);
  EXPECT_EQ(r.smoothness.alternations().sum(), 0);
  const auto& m = p.model();
  const auto& log = r.log;
  double worst = 0, knee_max = 0;
  const int knee = log.column("q_LKneeSag");
  for (int k = 0; k < log.rows(); ++k) {
    for (int i = 7; i < m.nq(); ++i)
      worst = std::max({worst, log.at(k, 1 + i) - m.qMax()[i], m.qMin()[i] - log.at(k, 1 + i)});
    knee_max = std::max(knee_max, log.at(k, knee));
    ASSERT_LE(log.at(k, log.column("LWrist_error")), 0.01);
    ASSERT_LE(log.at(k, log.column("RWrist_error")), 0.01);
    // The trunk stays upright: Upright's error is over its rows (the Waist's orientation), not its position.
    ASSERT_LE(log.at(k, log.column("Upright_error")), 1e-3);
  }
  EXPECT_LE(worst, 1e-9);
  // The knee reaches its (soft, 0.02 rad inside the URDF's) limit: the squat is the paper's scenario.
  EXPECT_GT(knee_max, m.qMax()[m.jointIndexQ("LKneeSag")] - 0.02 - 1e-3);
}

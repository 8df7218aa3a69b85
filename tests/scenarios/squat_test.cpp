// The founding paper's squat (COMAN, floating base, 1 kHz): under iHQP no joint ever leaves its limits and
// the feet stay put; under eHQP (which ignores inequalities) the CoM is tracked and the knee passes its limit.
#include <gtest/gtest.h>

#include "common/squat_problem.h"
#include "mot/solvers/ehqp.h"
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
    trace.max_foot_drift = std::max(trace.max_foot_drift, (p.lfoot->actualPose().translation() - foot0).norm());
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

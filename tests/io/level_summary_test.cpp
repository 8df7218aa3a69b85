// The run summary's per-level lines (mot/stack/level_watch.h, mot/io/run.h): when a level was not attained,
// and the rows that held it, checked against the log by the test's own arithmetic.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io_test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace {
using mot::io::testing::writeYaml;

// Panda's joint 4 driven by a posture towards 0.5 rad, beyond its upper limit (−0.0698): attained (v = λ e)
// until JointLimits bind near the limit, then unattained to the end with that bound saturated.
std::string pandaYaml(const std::string& name, const std::string& initial4, const std::string& extra_constraint,
                      double duration) {
  std::ostringstream y;
  y << "model:\n  urdf: " << mot::testing::modelPath("panda/panda.urdf")
    << "\n  initial_configuration: {panda_joint2: -0.3, panda_joint4: " << initial4 << ", panda_joint6: 1.9}\n"
    << "tasks:\n  Posture: {type: Postural, lambda: 2, reference: {panda_joint4: 0.5}}\n"
    << "constraints:\n  JointLimits: {type: JointLimits}\n" << extra_constraint
    << "stack: \"Posture << JointLimits" << (extra_constraint.empty() ? "" : " << VelocityLimits") << "\"\n"
    << "run:\n  dt: 0.001\n  duration: " << duration << "\n";
  return writeYaml(name, y.str());
}

TEST(LevelSummary, AJointLimitThatStopsThePostureIsNamedFromTheCycleItBinds) {
  for (const std::string solver : {"iHQP", "eHQP"}) {
    mot::io::LoadOverrides overrides;
    overrides.solver = solver;
    auto p = mot::io::loadProblem(pandaYaml("level_summary.yaml", "-2.2", "", 2.0), overrides);
    const auto r = mot::io::runClosedLoop(p);
    ASSERT_EQ(r.status_counts[0], r.cycles);
    // The test's own attainment, from the log: the posture's residual v − λ (q_ref − q) over every joint
    // (q_ref is the initial posture except joint 4), against 1e-6·max(1, ‖b‖).
    const auto& log = r.log;
    const int j4 = p.model().jointIndexQ("panda_joint4"), nq = p.model().nq();
    const Eigen::VectorXd q0 = p.initialConfiguration();
    Eigen::VectorXd ref = q0;
    ref[j4] = 0.5;
    std::int64_t unattained = 0;
    double since = -1;
    for (int k = 0; k < log.rows(); ++k) {
      Eigen::VectorXd q(nq), v(nq);
      for (int i = 0; i < nq; ++i) {
        q[i] = log.at(k, 1 + i);
        v[i] = log.at(k, 1 + nq + i);
      }
      const Eigen::VectorXd b = 2.0 * (ref - q);
      if ((v - b).norm() > 1e-6 * std::max(1.0, b.norm())) {
        ++unattained;
        if (since < 0) since = log.at(k, 0);
      } else {
        since = -1;
      }
    }
    const auto& level = r.levels.levels().at(0);
    EXPECT_EQ(level.unattained, unattained);
    const std::string summary = mot::io::summarize(p, r);
    if (solver == "eHQP") {
      // eHQP ignores inequalities (ehqp.h): the posture is attained throughout, through the limit.
      EXPECT_EQ(unattained, 0);
      EXPECT_EQ(summary.find("unattained"), std::string::npos) << summary;
      EXPECT_GT(r.q_final[j4], p.model().qMax()[j4] + 0.1);
      continue;
    }
    ASSERT_GT(since, 0.3);  // it binds close to the limit, well into the run
    EXPECT_NEAR(level.since, since, 1e-12);
    EXPECT_EQ(level.since, level.first) << "one stretch, to the end";
    EXPECT_EQ(level.failed, 0);
    // At the end joint 4 sits at its limit.
    EXPECT_NEAR(r.q_final[j4], p.model().qMax()[j4], 1e-3);

    char expected[160];
    std::snprintf(expected, sizeof expected, "level 0 (Posture) unattained from t = %.4g s to the end (%lld of %d cycles)",
                  since, static_cast<long long>(unattained), r.cycles);
    // The only row that held it, at every one of those cycles.
    const std::string saturated = "; saturated: JointLimits[panda_joint4].upper (" + std::to_string(unattained) + " cycles)\n";
    EXPECT_NE(summary.find(std::string(expected) + saturated), std::string::npos) << summary;
  }
}

TEST(LevelSummary, AFailedRunNamesTheFailedLevelAndTheConflictOfItsFirstCycle) {
  // Joint 4 starts above its upper limit: JointLimits asks for v₄ ≤ −69.8 rad/s, VelocityLimits at half speed
  // allow 1.09 rad/s. Every cycle is Infeasible at level 0.
  auto p = mot::io::loadProblem(pandaYaml("level_summary_failed.yaml", "0.0",
                                          "  VelocityLimits: {type: VelocityLimits, scale: 0.5}\n", 0.05));
  const auto r = mot::io::runClosedLoop(p);
  ASSERT_EQ(r.status_counts[1], r.cycles);
  EXPECT_EQ(r.first_failure,
            "level 0 (Posture): Infeasible; conflict: JointLimits[panda_joint4].upper, VelocityLimits[panda_joint4].lower");
  const auto& level = r.levels.levels().at(0);
  EXPECT_EQ(level.failed, r.cycles);
  EXPECT_EQ(level.first_failure, mot::solvers::Status::Infeasible);
  EXPECT_EQ(level.unsolved, level.unattained);
  const std::string summary = mot::io::summarize(p, r);
  EXPECT_NE(summary.find("  first failure: " + r.first_failure + "\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("level 0 (Posture) failed at 51 of 51 cycles, the first (t = 0 s) Infeasible\n"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("; not solved at 51 of those cycles (a failed cycle)\n"), std::string::npos) << summary;
}

// Collision rows hold the closest pairs of each cycle, so a row's index means a different pair from cycle to
// cycle: the summary counts by pair (Constraint::rowSubject), each pair at most once per cycle, and names
// it by its links. examples/reach_across.yaml: COMAN's arms reach across its body.
TEST(LevelSummary, CollisionRowsAreCountedAndNamedByTheirPair) {
  auto p = mot::io::loadProblem(std::string(MOT_SOURCE_DIR) + "/examples/reach_across.yaml");
  const auto r = mot::io::runClosedLoop(p);
  const std::string summary = mot::io::summarize(p, r);
  EXPECT_NE(summary.find("SelfCollision[RSoftHand/LSoftHand] ("), std::string::npos) << summary;
  EXPECT_EQ(summary.find("SelfCollision[3"), std::string::npos) << summary;  // never a row index
  for (const auto& level : r.levels.levels()) {
    for (std::size_t k = 0; k < level.lower.size(); ++k) {
      EXPECT_LE(level.lower[k], level.unattained);
      EXPECT_LE(level.upper[k], level.unattained);
    }
  }
  // Each pair named once per line.
  std::istringstream lines(summary);
  for (std::string line; std::getline(lines, line);) {
    for (std::size_t at = line.find("SelfCollision["); at != std::string::npos; at = line.find("SelfCollision[", at + 1)) {
      const std::string name = line.substr(at, line.find(']', at) - at + 1);
      EXPECT_EQ(line.find(name, at + 1), std::string::npos) << name << " twice in\n" << line;
    }
  }
}

// The dynamics are equalities: they push at every cycle, so they are listed as held, by their coordinate,
// apart from the rows that reached a limit. examples/torque_squat.yaml: the knees reach theirs.
TEST(LevelSummary, EqualitiesAreListedApartAndNamedByCoordinate) {
  auto p = mot::io::loadProblem(std::string(MOT_SOURCE_DIR) + "/examples/torque_squat.yaml");
  const auto r = mot::io::runClosedLoop(p);
  const std::string summary = mot::io::summarize(p, r);
  const std::size_t level1 = summary.find("level 1 (CoM) unattained");
  ASSERT_NE(level1, std::string::npos) << summary;
  const std::string line = summary.substr(level1, summary.find('\n', level1) - level1);
  const std::size_t saturated = line.find("; saturated: "), equalities = line.find("; equalities held: ");
  ASSERT_NE(saturated, std::string::npos) << line;
  ASSERT_NE(equalities, std::string::npos) << line;
  EXPECT_LT(saturated, equalities);
  EXPECT_NE(line.find("JointLimits[qddot[LKneeSag]].upper", saturated), std::string::npos) << line;
  const std::string held = line.substr(equalities);
  for (const char* axis : {"base_x", "base_y", "base_z", "base_wx", "base_wy", "base_wz"})
    EXPECT_NE(held.find(std::string("constraint(Dynamics)[") + axis + "]"), std::string::npos) << line;
  EXPECT_EQ(line.substr(saturated, equalities - saturated).find("Dynamics"), std::string::npos) << line;
  EXPECT_EQ(summary.find("constraint(Dynamics)[0]"), std::string::npos) << summary;
}

}  // namespace

// examples/reach_across.yaml in closed loop: COMAN's left hand reaches through its trunk; SelfCollision keeps
// every pair at d_s in `mot run` and, measured on the simulated robot, in `mot sim`; inactive (measuring only)
// the same motion goes through the trunk. The YAML types and their bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/test_utils.h"
#include "mot/constraints/velocity/convex_hull.h"
#include "mot/constraints/velocity/self_collision.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"
#include "mot/io/sim_run.h"

namespace {

std::string writeExample(const std::string& name, const std::vector<std::pair<std::string, std::string>>& replacements) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << mot::testing::exampleText("reach_across.yaml", replacements);
  return path;
}

double closest(const mot::io::Log& log, const std::string& column) {
  const int c = log.column(column);
  double d = 1e9;
  for (int k = 0; k < log.rows(); ++k) d = std::min(d, log.at(k, c));
  return d;
}

TEST(ReachAcross, SelfCollisionHoldsInRunAndSimAndTheSameMotionCollidesWithout) {
  const std::vector<std::pair<std::string, std::string>> shorter = {{"duration: 4", "duration: 2.6"}};
  auto guarded = mot::io::loadProblem(writeExample("reach_on.yaml", shorter));
  const auto run = mot::io::runClosedLoop(guarded);
  const double d_run = closest(run.log, "SelfCollision_distance");
  auto guarded_sim = mot::io::loadProblem(writeExample("reach_on_sim.yaml", shorter));
  const auto sim = mot::io::runSimulation(guarded_sim);
  ASSERT_TRUE(sim.error.empty()) << sim.error;
  EXPECT_FALSE(sim.fell);
  const double d_sim = closest(sim.run.log, "SelfCollision_distance");  // on the measured (simulated) state

  auto replacements = shorter;
  replacements.emplace_back("xi: 0.2, within: [AccelerationLimits]}", "xi: 0.2, within: [AccelerationLimits], active: false}");
  auto free = mot::io::loadProblem(writeExample("reach_off.yaml", replacements));
  const auto unguarded = mot::io::runClosedLoop(free);
  const double d_free = closest(unguarded.log, "SelfCollision_distance");
  std::printf("reach across: closest %.4f m (run), %.4f m (sim, measured), %.4f m without the constraint; %d of %d "
              "cycles fell back\n", d_run, d_sim, d_free, run.fallbacks, run.cycles);
  EXPECT_LT(d_free, -0.02) << "without SelfCollision the hand goes through the trunk";
  EXPECT_GE(d_run, 0.02 - 1e-4);
  EXPECT_GT(d_sim, 0.0) << "no self-contact in the simulated robot";
  EXPECT_GE(d_sim, 0.02 - 2e-3);  // the servos' tracking error (mm) on top
  EXPECT_LT(run.fallbacks, run.cycles / 20);  // see collision_damper.h: rows and the acceleration box can still conflict
  // Every solution meets every row; only the fallback of a failed cycle (bounds only) may not.
  EXPECT_LT(run.statistics.worst_violation, 1e-9);
  EXPECT_LT(sim.run.statistics.worst_violation, 1e-9);
  if (run.fallbacks > 0) {
    EXPECT_GT(run.statistics.worst_fallback_violation, 0.0);
  }
}

TEST(ReachAcross, YamlTypesAndBadInput) {
  // StaticStability is ConvexHull's other name.
  const std::string base = mot::testing::exampleText("reach_across.yaml");
  auto with = [&](const std::string& extra) {
    const std::string path = ::testing::TempDir() + "reach_types.yaml";
    std::string text = base;
    text.replace(text.find("  SelfCollision:"), 0, extra);
    std::ofstream(path) << text;
    return path;
  };
  auto p = mot::io::loadProblem(with("  Balance: {type: StaticStability, links: [l_sole, r_sole, l_toe, r_toe]}\n"));
  EXPECT_TRUE(std::dynamic_pointer_cast<mot::constraints::velocity::StaticStability>(p.constraint("Balance")));
  auto expectError = [&](const std::string& extra, const std::string& words) {
    try {
      (void)mot::io::loadProblem(with(extra));
      ADD_FAILURE() << "accepted: " << extra;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("reach_types.yaml:"), std::string::npos) << e.what();
    }
  };
  expectError("  Bad: {type: SelfCollision, d_s: -0.01}\n", "d_s must be >= 0");
  expectError("  Bad: {type: SelfCollision, d_s: 0.05, d_i: 0.03}\n", "d_i must be > d_s");
  expectError("  Bad: {type: SelfCollision, xi: 0}\n", "xi must be > 0");
  expectError("  Bad: {type: SelfCollision, pairs: [[LForarm, Waist]]}\n", "did you mean 'LForearm'");
  expectError("  Bad: {type: SelfCollision, pairs: [[LForearm]]}\n", "a pair is two link names");
  expectError("  Bad: {type: SelfCollision, radius: {LForearm: -0.1}}\n", "must be > 0");
  expectError("  Bad: {type: SelfCollision, max_rows: 0}\n", "max_rows");
  expectError("  Bad: {type: CollisionAvoidance}\n", "no boxes or planes");
}

}  // namespace

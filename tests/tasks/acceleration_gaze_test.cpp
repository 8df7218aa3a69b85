// acceleration::Gaze (mot/tasks/acceleration/gaze.h): its s̈ at q̈ = 0 against finite differences of its own
// A v (central, random COMAN states, links on the arms, the torso and a foot); its direction, rows and error
// against velocity::Gaze's; its PD law; then in mot sim, the G1's palm turned by it to look at a point 0.3 rad
// off its axis under the torque stack of examples/g1_torque_reach.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/sim_run.h"
#include "mot/tasks/acceleration/gaze.h"
#include "mot/tasks/velocity/gaze.h"

using Eigen::VectorXd;
namespace acc = mot::tasks::acceleration;

namespace {

using State = mot::testing::RandomMotion;
State randomState(std::mt19937& rng) { return mot::testing::randomComanMotion(rng); }

}  // namespace

TEST(AccelerationGaze, DirectionRateOfChangeMatchesFiniteDifferences) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const double eps = 1e-6;
  for (int trial = 0; trial < 6; ++trial) {
    State s = randomState(rng);
    const VectorXd qp = s.along(eps), qm = s.along(-eps);
    for (const char* link : {"LSoftHand", "DWYTorso", "r_sole"}) {
      acc::Gaze gaze(s.model, link, Eigen::Vector3d(0.3, -1.0, 0.5), "look");
      gaze.setTarget(Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng)));
      gaze.setGains(0.0, 0.0);  // b = −c, the s̈ of q̈ = 0
      s.set(qp);
      gaze.update();
      const VectorXd Avp = gaze.A() * s.v;
      s.set(qm);
      gaze.update();
      const VectorXd Avm = gaze.A() * s.v;
      s.set(s.q);
      gaze.update();
      const VectorXd fd = (Avp - Avm) / (2 * eps);
      // b is s̈'s tangent part; its part along s is −|ṡ|² (s stays unit).
      const Eigen::Vector3d s_ = gaze.direction(), s_dot = gaze.directionRate();
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - s_ * s_.transpose();
      EXPECT_LT((gaze.b() + P * fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << link << " trial " << trial;
      EXPECT_NEAR(s_.dot(fd), -s_dot.squaredNorm(), 1e-5 * std::max(1.0, fd.norm())) << link;
      EXPECT_LT(std::abs(s_.dot(gaze.b())), 1e-12) << link;
      // ṡ = A v, and ṡ is the derivative of s.
      EXPECT_LT((gaze.directionRate() - gaze.A() * s.v).norm(), 1e-12) << link;
    }
  }
}

TEST(AccelerationGaze, SameDirectionRowsAndErrorAsTheVelocityGazeAndAPdLaw) {
  std::mt19937 rng(31);
  State s = randomState(rng);
  const Eigen::Vector3d axis(0.0, 0.0, 1.0), target(0.8, -0.4, 1.3);
  acc::Gaze a(s.model, "LSoftHand", axis, "a");
  mot::tasks::velocity::Gaze v(s.model, "LSoftHand", axis, "v");
  a.setTarget(target);
  v.setTarget(target);
  a.update();
  v.update();
  EXPECT_LT((a.A() - v.A()).norm(), 1e-12);
  EXPECT_LT((a.direction() - v.direction()).norm(), 1e-14);
  EXPECT_LT((a.error() - v.error()).norm(), 1e-14);
  EXPECT_GT(a.error().norm(), 0.1);
  // At rest the rates vanish: b = K_p e.
  s.v.setZero();
  s.set(s.q);
  a.setGains(25.0, 10.0);
  a.update();
  EXPECT_LT((a.b() - 25.0 * a.error()).norm(), 1e-12);
  // The default target is 1 m along the axis: no error. Bad input is named.
  acc::Gaze still(s.model, "DWYTorso", Eigen::Vector3d::UnitX(), "still");
  still.update();
  EXPECT_LT(still.error().norm(), 1e-12);
  mot::testing::expectInvalidArgument([&] { acc::Gaze(s.model, "DWYTorso", Eigen::Vector3d::Zero(), "bad"); }, "axis");
  mot::testing::expectInvalidArgument([&] { acc::Gaze(s.model, "DWYTorsoo", Eigen::Vector3d::UnitX(), "bad"); }, "DWYTorso");
  mot::testing::expectInvalidArgument([&] { still.setTarget(Eigen::Vector3d(0, NAN, 0)); }, "target");
  // The velocity twin checks its axis alike (both read one FrameFeature and one GazeRows).
  mot::testing::expectInvalidArgument(
      [&] { mot::tasks::velocity::Gaze(s.model, "DWYTorso", Eigen::Vector3d(NAN, 0, 0), "bad"); },
      "velocity::Gaze 'bad': the axis");
  mot::testing::expectInvalidArgument(
      [&] { mot::tasks::velocity::Gaze(s.model, "DWYTorso", Eigen::Vector3d::Zero()); }, "DWYTorso': the axis");
}

// The torque stack of examples/g1_torque_reach.yaml with the palm's position level replaced by a gaze of the
// palm (its x axis, a hand camera's) at a point 0.3 rad off that axis, 0.5 m away: the arm turns the palm to
// it, the robot standing. Stiff like the palm's task there (kp 400): the arm joints' friction (0.1 N m) is
// not compensated, and it is what holds the last hundredths of a radian.
TEST(AccelerationGaze, G1TurnsItsPalmToLookUnderTheTorqueStack) {
  std::string text = mot::testing::exampleText(
      "g1_torque_reach.yaml", {{"{type: Cartesian, link: left_palm, base_link: pelvis, kp: 400, indices: [0, 1, 2]}",
                                "{type: Gaze, link: left_palm, kp: 400, kd: 40, disabled_joints: [torso_joint]}"},
                               {"  duration: 5\n", "  duration: 2\n"}});
  text = text.substr(0, text.find("  trajectories:")) + text.substr(text.find("sim:"));
  const std::string path = ::testing::TempDir() + "g1_torque_palm_gaze.yaml";
  std::ofstream(path) << text;

  auto p = mot::io::loadProblem(path);
  auto look = std::dynamic_pointer_cast<acc::Gaze>(p.task("LPalm"));
  ASSERT_TRUE(look);
  const Eigen::Isometry3d palm = p.model().getPose("left_palm");
  const Eigen::Vector3d axis = palm.linear().col(0);
  const Eigen::Vector3d turn = axis.cross(Eigen::Vector3d::UnitZ()).normalized();
  look->setTarget(palm.translation() + 0.5 * (Eigen::AngleAxisd(0.3, turn) * axis));

  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);  // every cycle Optimal
  for (int i = 0; i < static_cast<int>(r.contact_links.size()); ++i) {
    EXPECT_LT(r.max_slip_mm[i], 0.5) << r.contact_links[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.lift_off_cycles[i], 0) << r.contact_links[static_cast<std::size_t>(i)];
  }
  EXPECT_EQ(r.run.smoothness.alternations().sum(), 0);
  EXPECT_LT(r.run.smoothness.maxDv().maxCoeff(), 0.25);
  // The error (rad) starts at 0.3, is below 0.05 after 0.3 s and ends below 0.015.
  const auto& log = r.run.log;
  const int e = log.column("LPalm_error");
  EXPECT_NEAR(log.at(0, e), 0.3, 1e-3);
  EXPECT_LT(log.at(300, e), 0.05);
  EXPECT_LT(log.at(log.rows() - 1, e), 0.015);
  std::printf("G1 palm gaze: error %.4f -> %.4f (0.3 s) -> %.4f rad, max |dv| %.4f\n", log.at(0, e), log.at(300, e),
              log.at(log.rows() - 1, e), r.run.smoothness.maxDv().maxCoeff());
}

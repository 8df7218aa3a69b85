// Public robots in mot sim, as their projects ship them (../shared/models):
//  - Unitree G1 from MuJoCo Menagerie's MJCF, whose own physics the simulator keeps (its collision geoms,
//    joint ranges, damping, friction and armature), under the velocity stack (examples/g1_squat.yaml,
//    examples/g1_reach.yaml: position servos) and the torque stack (examples/g1_torque_squat.yaml: inverse
//    dynamics on motors; examples/g1_torque_reach.yaml); Unitree H1, whose legs have 5 joints, standing under the torque stack
//    (examples/h1_torque_stand.yaml);
//  - PAL Talos from example-robot-data's URDF and SRDF, its STL collision meshes the feet, squatting under
//    the velocity stack (examples/talos_squat.yaml);
//  - Unitree Go1 from example-robot-data, standing and crouching on its four point feet under the torque
//    stack (examples/go1_torque_stand.yaml).
// Each run is asserted like the COMAN scenes: no fall, every cycle Optimal, slip and lift-off, the measured
// joints within their ranges, smoothness (|Δv| per cycle, sustained alternations), tracking.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/sim_run.h"

namespace {

mot::io::SimResult simulate(mot::io::LoadedProblem& p, const char* what) {
  auto r = mot::io::runSimulation(p);
  std::printf("%s: %d cycles, fell %d, max slip %.3f mm, lift-off %d cycles, max |dv| %.4f, real-time factor %.2f\n", what,
              r.run.cycles, r.fell, r.max_slip_mm.size() ? r.max_slip_mm.maxCoeff() : 0.0, r.lift_off_cycles.sum(),
              r.run.smoothness.maxDv().maxCoeff(),
              r.realTimeFactor());
  return r;
}

void expectStoodWell(const mot::io::LoadedProblem& p, const mot::io::SimResult& r, double max_slip_mm) {
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);  // every cycle Optimal
  for (int i = 0; i < static_cast<int>(r.contact_links.size()); ++i) {
    EXPECT_LT(r.max_slip_mm[i], max_slip_mm) << r.contact_links[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.lift_off_cycles[i], 0) << r.contact_links[static_cast<std::size_t>(i)];
  }
  // The measured joints stay within their ranges (MuJoCo's soft end stops would let a joint pushed into
  // one pass it by a few mrad: none is).
  const auto& m = p.model();
  const auto& log = r.run.log;
  for (int iq = 7; iq < m.nq(); ++iq) {
    const int c = log.column("q_" + m.qNames()[static_cast<std::size_t>(iq)]);
    for (int k = 0; k < log.rows(); ++k) {
      ASSERT_GE(log.at(k, c), m.qMin()[iq] - 1e-3) << m.qNames()[static_cast<std::size_t>(iq)] << " at t = " << log.at(k, 0);
      ASSERT_LE(log.at(k, c), m.qMax()[iq] + 1e-3) << m.qNames()[static_cast<std::size_t>(iq)] << " at t = " << log.at(k, 0);
    }
  }
  // The feet carry the robot at the end (their contact frames level: fz is the vertical force).
  double fz = 0;
  for (const auto& link : r.contact_links) fz += log.at(log.rows() - 1, log.column(link + "_fz"));
  const double weight = m.getMass() * 9.81;
  if (r.contact_links.size() == 2) {
    EXPECT_NEAR(fz, weight, 0.05 * weight);
  }
}

double columnAt(const mot::io::SimResult& r, const std::string& column, int row) {
  return r.run.log.at(row < 0 ? r.run.log.rows() + row : row, r.run.log.column(column));
}

// The CoM follows its reference within `max_error` all along and ends `drop` (m, to `tolerance`) lower.
void expectCoMFollows(const mot::io::SimResult& r, double max_error, double drop, double tolerance) {
  for (int k = 0; k < r.run.log.rows(); ++k) ASSERT_LT(columnAt(r, "CoM_error", k), max_error) << "t = " << 1e-3 * k;
  EXPECT_NEAR(columnAt(r, "CoM_z", 0) - columnAt(r, "CoM_z", -1), drop, tolerance);
}

}  // namespace

TEST(PublicRobotsSim, G1SquatsIntoItsAnkleLimitsUnderTheVelocityStack) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/g1_squat.yaml");
  const auto r = simulate(p, "G1 squat (velocity stack, servos)");
  expectStoodWell(p, r, 2.0);
  EXPECT_LE(r.run.smoothness.maxDv().maxCoeff(), 20.0 * p.run().dt + 1e-9);  // a_max·dt
  EXPECT_EQ(r.run.smoothness.sustainedAlternations().sum(), 0);
  EXPECT_LE(r.max_tracking.maxCoeff(), 0.02);
  // Standing (the first 0.5 s): the CoM holds to a millimetre.
  for (int k = 0; k < 500; ++k) ASSERT_LT(columnAt(r, "CoM_error", k), 1e-3) << "t = " << 1e-3 * k;
  // Asked 0.2 m down, it goes as far as its ankles let it: they end at their lower limit (within the
  // JointLimits margin and the servo's lag), and the CoM short of its reference.
  const auto& m = p.model();
  for (const char* ankle : {"left_ankle_pitch_joint", "right_ankle_pitch_joint"})
    EXPECT_LT(columnAt(r, std::string("q_") + ankle, -1) - m.qMin()[m.jointIndexQ(ankle)], 0.03) << ankle;
  const double drop = columnAt(r, "CoM_z", 0) - columnAt(r, "CoM_z", -1);
  EXPECT_GT(drop, 0.12);
  EXPECT_GT(columnAt(r, "CoM_error", -1), 0.01);
}

TEST(PublicRobotsSim, G1ReachesWithItsLeftHandStanding) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/g1_reach.yaml");
  const auto r = simulate(p, "G1 reach (velocity stack, servos)");
  expectStoodWell(p, r, 1.0);
  EXPECT_LE(r.run.smoothness.maxDv().maxCoeff(), 20.0 * p.run().dt + 1e-9);
  EXPECT_EQ(r.run.smoothness.alternations().sum(), 0);
  EXPECT_LE(r.max_tracking.maxCoeff(), 0.02);
  for (int k = 0; k < r.run.log.rows(); ++k) ASSERT_LT(columnAt(r, "LPalm_error", k), 2e-3) << "t = " << 1e-3 * k;
  EXPECT_LT(columnAt(r, "LPalm_error", -1), 1e-4);
  EXPECT_LT(columnAt(r, "CoM_error", -1), 2e-3);
}

TEST(PublicRobotsSim, G1StandsAndSquatsUnderTheTorqueStack) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/g1_torque_squat.yaml");
  const auto r = simulate(p, "G1 squat (torque stack, motors)");
  expectStoodWell(p, r, 0.5);
  EXPECT_EQ(r.run.smoothness.alternations().sum(), 0);
  expectCoMFollows(r, 2e-3, 0.1, 2e-3);
}

TEST(PublicRobotsSim, TalosSquatsOnItsMeshFeet) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/talos_squat.yaml");
  const auto r = simulate(p, "Talos squat (velocity stack, servos)");
  EXPECT_EQ(r.skipped_meshes, 0);  // every collision mesh is in the physics
  expectStoodWell(p, r, 1.5);
  EXPECT_LE(r.run.smoothness.maxDv().maxCoeff(), 20.0 * p.run().dt + 1e-9);
  EXPECT_EQ(r.run.smoothness.sustainedAlternations().sum(), 0);
  EXPECT_LE(r.max_tracking.maxCoeff(), 0.02);
  expectCoMFollows(r, 1.5e-2, 0.15, 5e-3);
}

TEST(PublicRobotsSim, Go1StandsAndCrouchesOnItsFourPointFeetUnderTheTorqueStack) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/go1_torque_stand.yaml");
  const auto r = simulate(p, "Go1 stand (torque stack, motors, point feet)");
  // The feet's 2 cm spheres roll as the calves turn: the contact frames move by a few mm without slipping.
  expectStoodWell(p, r, 5.0);
  EXPECT_EQ(r.run.smoothness.sustainedAlternations().sum(), 0);
  expectCoMFollows(r, 1e-2, 0.05, 5e-3);
  // The four forces carry the robot: the feet's frames turn with the calves, so their magnitudes (nearly
  // vertical forces) add up to the weight.
  double f = 0;
  for (const auto& link : r.contact_links)
    f += Eigen::Vector3d(columnAt(r, link + "_fx", -1), columnAt(r, link + "_fy", -1), columnAt(r, link + "_fz", -1)).norm();
  EXPECT_NEAR(f, p.model().getMass() * 9.81, 0.05 * p.model().getMass() * 9.81);
}

TEST(PublicRobotsSim, Iiwa14ReachesAroundABoxWithCollisionAvoidance) {
  // The file's collision spheres (mot/collision/robot_geometry.h reads an MJCF's colliding geoms).
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/iiwa14_reach_around_box.yaml");
  const auto r = simulate(p, "iiwa14 reach around a box (velocity stack, servos)");
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);
  EXPECT_LE(r.run.smoothness.maxDv().maxCoeff(), 20.0 * p.run().dt + 1e-9);
  EXPECT_EQ(r.run.smoothness.sustainedAlternations().sum(), 0);
  EXPECT_LE(r.max_tracking.maxCoeff(), 0.02);
  double closest = 1e9;
  for (int k = 0; k < r.run.log.rows(); ++k) closest = std::min(closest, columnAt(r, "Avoid_distance", k));
  EXPECT_GE(closest, 0.03 - 1e-4);
  EXPECT_LT(columnAt(r, "Flange_error", -1), 1e-3);  // around the box, at the target
  // Without the constraint's rows the same flange goes through the box (the dampers still measure).
  auto free = mot::io::loadProblem(mot::testing::writeTempFile(
      "iiwa14_free.yaml", mot::testing::exampleText("iiwa14_reach_around_box.yaml",
                                                    {{"xi: 0.2, within: [AccelerationLimits]}", "xi: 0.2, active: false}"}})));
  const auto f = mot::io::runSimulation(free);
  double through = 1e9;
  for (int k = 0; k < f.run.log.rows(); ++k) through = std::min(through, columnAt(f, "Avoid_distance", k));
  std::printf("iiwa14: closest approach %.4f m with the constraint, %.4f m without\n", closest, through);
  EXPECT_LT(through, 0.0);
}

TEST(PublicRobotsSim, H1StandsOnItsFiveJointLegsUnderTheTorqueStack) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/h1_torque_stand.yaml");
  const auto r = simulate(p, "H1 stand (torque stack, motors)");
  expectStoodWell(p, r, 1.5);
  EXPECT_EQ(r.run.smoothness.alternations().sum(), 0);
  EXPECT_LT(r.run.smoothness.maxDv().maxCoeff(), 0.1);
  expectCoMFollows(r, 2e-3, 0.0, 2e-3);
}

TEST(PublicRobotsSim, G1ReachesWithItsLeftHandUnderTheTorqueStack) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/g1_torque_reach.yaml");
  const auto r = simulate(p, "G1 reach (torque stack, motors)");
  expectStoodWell(p, r, 0.5);
  EXPECT_EQ(r.run.smoothness.alternations().sum(), 0);
  expectCoMFollows(r, 1.5e-3, 0.0, 1.5e-3);
  // The palm follows within 2 mm and ends within 1 mm: the arm's uncompensated joint friction (0.1 N m) against
  // the task's stiffness (kp 400).
  for (int k = 0; k < r.run.log.rows(); ++k) ASSERT_LT(columnAt(r, "LPalm_error", k), 2e-3) << "t = " << 1e-3 * k;
  EXPECT_LT(columnAt(r, "LPalm_error", -1), 1e-3);
}

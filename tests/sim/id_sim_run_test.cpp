// mot sim on an inverse-dynamics problem file (examples/torque_squat.yaml): the solution's torques go to
// MuJoCo's motors each cycle, from the measured state. The CoM reference goes 0.2 m down, deeper than the
// legs reach with the pelvis upright: the knees stop at their limit with the CoM 0.134 m down. Measured on
// the run's own log and result: every cycle Optimal, no fall, the soles' slip, the CoM's tracking until the
// knees arrive, the knees at their bound, the joint limits, the torques the motors applied against the
// URDF's effort limits, and the robot's smoothness (|Δv| per cycle, chatter).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/sim_run.h"

namespace {

const std::string kFile = std::string(MOT_SOURCE_DIR) + "/examples/torque_squat.yaml";

TEST(InverseDynamicsSimRun, TorqueSquatFromTheFileOnMotors) {
  auto p = mot::io::loadProblem(kFile);
  ASSERT_TRUE(p.isInverseDynamics());
  const auto r = mot::io::runSimulation(p);
  const auto& log = r.run.log;
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(log.rows(), p.run().cycles());
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);
  EXPECT_EQ(r.run.fallbacks, 0);
  EXPECT_FALSE(r.fell) << r.fall_reason;
  for (int i = 0; i < 2; ++i) EXPECT_LT(r.max_slip_mm[i], 0.5) << r.contact_links[static_cast<std::size_t>(i)];
  EXPECT_EQ(r.lift_off_cycles.sum(), 0);

  // The CoM (measured, from the log's position columns) on its reference until the knees arrive at their
  // bound (JointLimits: 5 mrad inside the URDF's), then still, as deep as the legs go.
  const auto& m = p.model();
  const int cz = log.column("CoM_z"), rz = log.column("CoM_ref_z");
  const int lk = log.column("q_LKneeSag"), rk = log.column("q_RKneeSag");
  const double knee_bound = m.qMax()[m.jointIndexQ("LKneeSag")] - 0.005;
  int arrival = -1;
  for (int k = 0; k < log.rows() && arrival < 0; ++k)
    if (log.at(k, lk) > knee_bound - 0.02) arrival = k;  // braking (at 20 rad/s²) begins
  ASSERT_GT(arrival, 0) << "the knees never reached their limit";
  double worst = 0.0;
  for (int k = 0; k < arrival; ++k) worst = std::max(worst, std::abs(log.at(k, cz) - log.at(k, rz)));
  EXPECT_LT(worst, 1e-3);
  const int last = log.rows() - 1;
  EXPECT_GT(log.at(0, cz) - log.at(last, cz), 0.12);
  EXPECT_GT(log.at(last, cz) - log.at(last, rz), 0.05);  // the reference is out of reach: level 1 unattained
  for (int c : {lk, rk}) EXPECT_NEAR(log.at(last, c), knee_bound, 1e-4);
  for (int k = arrival + 200; k < log.rows(); ++k)   // and stays there, still
    ASSERT_LT(std::abs(log.at(k, cz) - log.at(last, cz)), 1e-3) << "t = " << log.at(k, 0);
  // The pelvis upright throughout (q's base quaternion, w first; mot sim's fall test is 0.6 rad).
  double tilt = 0.0;
  for (int k = 0; k < log.rows(); ++k) {
    const Eigen::Quaterniond base(log.at(k, 4), log.at(k, 5), log.at(k, 6), log.at(k, 7));
    tilt = std::max(tilt, std::acos(std::clamp(base.normalized().toRotationMatrix()(2, 2), -1.0, 1.0)));
  }
  EXPECT_LT(tilt, 0.02);
  // The log's Upright error is over the rows the stack uses (indices [3, 4, 5]: the orientation), not the
  // pelvis's position, which the squat moves 0.13 m.
  double upright = 0.0;
  for (int k = 0; k < log.rows(); ++k) upright = std::max(upright, log.at(k, log.column("Upright_error")));
  EXPECT_LT(upright, 0.02);

  // Joint limits (URDF) at every measured state, to MuJoCo's soft-limit give; torques within the efforts.
  const int first_q = 7;
  double past = 0.0, load = 0.0;
  for (int k = 0; k < log.rows(); ++k) {
    for (int i = first_q; i < m.nq(); ++i) {
      const double q = log.at(k, 1 + i);
      past = std::max({past, q - m.qMax()[i], m.qMin()[i] - q});
    }
    for (int j = 6; j < m.nv(); ++j) {
      const double tau = log.at(k, log.column("tau_" + m.jointNameOfV(j)));
      load = std::max(load, std::abs(tau) / m.effortMax()[j]);
    }
  }
  EXPECT_LT(past, 1e-3);
  EXPECT_LE(load, 1.0 + 1e-9);
  // Smooth: no per-cycle chatter in the measured joint velocities but the knees' landing on their bound,
  // where the measured v rings at ±2 mm/s for about 15 ms before it settles (the bound is a one-cycle
  // position correction, and the motors' response is not the model's exactly).
  EXPECT_LT(r.run.smoothness.maxDv().maxCoeff(), 0.2);
  const Eigen::VectorXi& sustained = r.run.smoothness.sustainedAlternations();
  const int first = r.run.smoothness.first();
  for (int j = 0; j < sustained.size(); ++j) {
    const std::string joint = m.jointNameOfV(first + j);
    if (joint.find("Knee") == std::string::npos && joint.find("Ank") == std::string::npos)
      EXPECT_EQ(sustained[j], 0) << joint;
    else
      EXPECT_LE(sustained[j], 20) << joint;
  }
  RecordProperty("sustained_alternations", std::to_string(sustained.sum()));
  RecordProperty("com_error_m", std::to_string(worst));
  RecordProperty("base_tilt_rad", std::to_string(tilt));
  RecordProperty("limit_past_rad", std::to_string(past));
  RecordProperty("torque_load", std::to_string(load));
  std::printf("torque squat (mot sim): CoM error %.2e m until the knees arrive, down %.3f m, tilt %.2e rad, slip %.3f / "
              "%.3f mm, joints past limits %.2e, torque load %.3f, sustained alternations %d\n",
              worst, log.at(0, cz) - log.at(last, cz), tilt, r.max_slip_mm[0], r.max_slip_mm[1], past, load, sustained.sum());
}

TEST(InverseDynamicsSimRun, AReferenceModelStateIsRefused) {
  const std::string path = ::testing::TempDir() + "id_reference_state.yaml";
  std::string text = mot::testing::exampleText("torque_squat.yaml", {{"  foot_size: [0.2, 0.1]", "  foot_size: [0.2, 0.1]\n  model_state: reference"}});
  std::ofstream(path) << text;
  auto p = mot::io::loadProblem(path);
  mot::testing::expectInvalidArgument([&] { mot::io::runSimulation(p); }, "model_state");
}

}  // namespace

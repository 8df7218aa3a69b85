// mot sim on an inverse-dynamics problem file (examples/torque_squat.yaml): the solution's torques go to
// MuJoCo's motors each cycle, from the measured state. Measured on the run's own log and result: every cycle
// Optimal, no fall, the soles' slip, the CoM's tracking of its 0.1 m ramp, the joint limits, the torques the
// motors applied against the URDF's effort limits, and the robot's smoothness (|Δv| per cycle, chatter).
#include <gtest/gtest.h>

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

  // The CoM (measured, from the log's position columns) on its reference, and 0.1 m down at the end.
  const int cz = log.column("CoM_z"), rz = log.column("CoM_ref_z");
  double worst = 0.0;
  for (int k = 0; k < log.rows(); ++k) worst = std::max(worst, std::abs(log.at(k, cz) - log.at(k, rz)));
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(log.at(0, cz) - log.at(log.rows() - 1, cz), 0.1, 2e-3);

  // Joint limits (URDF) at every measured state, to MuJoCo's soft-limit give; torques within the efforts.
  const auto& m = p.model();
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
  // Smooth: no per-cycle chatter in the measured joint velocities.
  EXPECT_LT(r.run.smoothness.maxDv().maxCoeff(), 0.2);
  EXPECT_EQ(r.run.smoothness.sustainedAlternations().sum(), 0);
  RecordProperty("com_error_m", std::to_string(worst));
  RecordProperty("limit_past_rad", std::to_string(past));
  RecordProperty("torque_load", std::to_string(load));
  std::printf("torque squat (mot sim): CoM error %.2e m, slip %.3f / %.3f mm, joints past limits %.2e, torque load %.3f\n",
              worst, r.max_slip_mm[0], r.max_slip_mm[1], past, load);
}

TEST(InverseDynamicsSimRun, AReferenceModelStateIsRefused) {
  const std::string path = ::testing::TempDir() + "id_reference_state.yaml";
  std::string text = mot::testing::exampleText("torque_squat.yaml", {{"  foot_size: [0.2, 0.1]", "  foot_size: [0.2, 0.1]\n  model_state: reference"}});
  std::ofstream(path) << text;
  auto p = mot::io::loadProblem(path);
  mot::testing::expectInvalidArgument([&] { mot::io::runSimulation(p); }, "model_state");
}

}  // namespace

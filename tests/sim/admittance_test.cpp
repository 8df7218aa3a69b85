// The admittance tasks closed around MuJoCo's physics (mot sim): a constant force pushed on COMAN's left
// forearm sensor (MuJoCo's applied body force, run.external_wrenches) is read by the simulated force-torque
// sensor and moves the hand at the rate C·F; with a stiffness the hand settles where K balances F and comes
// back when the force is released; with no force the hand holds. JointAdmittance on Panda yields to the
// joint torques the same force makes, read from the servos. The simulator's sensor convention is checked
// against the applied force itself.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"
#include "mot/io/sim_run.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"

namespace {

using Eigen::VectorXd;

std::string writeYaml(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Fixed-base COMAN, left elbow bent; the hand task on the forearm's sensor frame, where the push acts
// (COMAN's URDF hangs l_arm_ft as a leaf on the forearm, so the simulated sensor feels what acts on it).
std::string comanYaml(const std::string& compliance, const std::string& stiffness, double start, double duration) {
  return "model:\n"
         "  urdf: " + mot::testing::modelPath("coman/coman.urdf") + "\n"
         "  srdf: " + mot::testing::modelPath("coman/coman.srdf") + "\n"
         "  initial_configuration: {LShSag: -0.3, LShLat: 0.3, LElbj: -1.2}\n"
         "tasks:\n"
         "  Hand: {type: CartesianAdmittance, link: l_arm_ft, sensor: l_arm_ft, lambda: 20,\n"
         "         compliance: [" + compliance + ", 0, 0, 0]" + stiffness + "}\n"
         "  Posture: {type: Postural, lambda: 5}\n"
         "constraints:\n"
         "  JointLimits: {type: JointLimits}\n"
         "  VelocityLimits: {type: VelocityLimits}\n"
         "stack: \"Hand / Posture << JointLimits << VelocityLimits\"\n"
         "run:\n"
         "  dt: 0.001\n"
         "  duration: 3\n"
         "  external_wrenches:\n"
         "    - {link: l_arm_ft, force: [10, 0, 0], start: " + std::to_string(start) + ", duration: " +
         std::to_string(duration) + "}\n"
         "sim: {}\n";
}

struct Trace {
  std::vector<double> x, x_ref, fx_task;
};

Trace trace(const mot::io::Log& log) {
  Trace t;
  const int x = log.column("Hand_x"), ref = log.column("Hand_ref_x"), w = log.column("Hand_wrench_fx");
  for (int k = 0; k < log.rows(); ++k) {
    t.x.push_back(log.at(k, x));
    t.x_ref.push_back(log.at(k, ref));
    t.fx_task.push_back(log.at(k, w));
  }
  return t;
}

}  // namespace

TEST(SimAdmittance, ForceTorqueSensorReadsTheAppliedForce) {
  const std::string urdf = mot::testing::modelPath("coman/coman.urdf");
  auto m = mot::model::loadModel(urdf, mot::testing::loadOptions(false, mot::testing::modelPath("coman/coman.srdf")));
  mot::sim::Options o;
  o.ft_sensors = {"l_arm_ft", "r_arm_ft"};
  mot::sim::Simulator sim(urdf, {}, o, *m);
  VectorXd q(m->nq());
  m->neutral(q);
  q[m->jointIndexQ("LElbj")] = -1.0;
  sim.reset(q);
  const VectorXd zero = VectorXd::Zero(m->nv());
  for (int k = 0; k < 200; ++k) {
    sim.setReference(q, zero);
    sim.step();
  }
  EXPECT_LT(sim.forceTorque(0).norm(), 1e-9);  // a massless sensor link, nothing pushing
  mot::model::Vector6d w;
  w << 3.0, -4.0, 12.0, 0.2, 0.0, -0.1;  // world axes, about the link's origin
  sim.setExternalWrench("l_arm_ft", w);
  for (int k = 0; k < 300; ++k) {
    sim.setReference(q, zero);
    sim.step();
  }
  m->setJointPosition(sim.q());
  m->update();
  const Eigen::Matrix3d R = m->getPose("l_arm_ft").linear();
  mot::model::Vector6d expected;
  expected << R.transpose() * w.head<3>(), R.transpose() * w.tail<3>();
  EXPECT_LT((sim.forceTorque(0) - expected).norm(), 1e-6 * w.norm()) << sim.forceTorque(0).transpose();
  EXPECT_LT(sim.forceTorque(1).norm(), 1e-9);  // the other arm feels nothing
  sim.clearExternalWrenches();
  for (int k = 0; k < 10; ++k) sim.step();
  EXPECT_LT(sim.forceTorque(0).norm(), 1e-9);
  EXPECT_THROW(sim.setExternalWrench("l_arm_fx", w), std::invalid_argument);
  mot::sim::Options twice;
  twice.ft_sensors = {"l_arm_ft", "l_arm_ft"};
  EXPECT_THROW(mot::sim::Simulator(urdf, {}, twice, *m), std::invalid_argument);
}

TEST(SimAdmittance, ConstantForceMovesTheHandAtComplianceTimesForce) {
  // 10 N along x from 0.5 s to 2.0 s; C = 0.002 m/(N s): 0.02 m/s.
  auto p = mot::io::loadProblem(writeYaml("adm_rate.yaml", comanYaml("0.002, 0.002, 0.002", "", 0.5, 1.5)));
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);  // every cycle Optimal
  const Trace t = trace(r.run.log);
  // With no force (the first 0.5 s) the reference does not move at all, and the hand holds once the
  // servos have taken the arm's weight (a 0.2 mm sag in the first 20 ms, which the IK takes back by 0.3 s).
  for (int k = 0; k < 500; ++k) {
    EXPECT_EQ(t.x_ref[k], t.x_ref[0]) << "t = " << k * 1e-3;
    EXPECT_LT(std::abs(t.x[k] - t.x[0]), 3e-4) << "t = " << k * 1e-3;
    if (k >= 300) {
      EXPECT_LT(std::abs(t.x[k] - t.x[0]), 2e-5) << "t = " << k * 1e-3;
    }
  }
  // The simulated sensor, moved to the hand, reads the 10 N.
  EXPECT_NEAR(t.fx_task[1500], 10.0, 0.05);
  // The measured hand moves at C·F once the filter has settled (0.7 s to 2.0 s).
  const double rate = (t.x[2000] - t.x[700]) / 1.3;
  EXPECT_NEAR(rate, 0.02, 0.05 * 0.02) << "measured " << rate << " m/s";
  // No stiffness: it stays where it went after the release, the reference with it.
  EXPECT_NEAR(t.x[2999], t.x[2200], 2e-5);
  EXPECT_NEAR(t.x[2999] - t.x[0], 1.5 * 0.02, 0.05 * 0.03);
  EXPECT_LT(std::abs(t.x[2999] - t.x_ref[2999]), 1e-4);  // tracked
}

TEST(SimAdmittance, StiffnessSettlesWhereItBalancesTheForceAndReturns) {
  // K = 500 N/m and C = 0.02 m/(N s): time constant 1/(C K) = 0.1 s; 10 N settles at 2 cm.
  const std::string yaml = comanYaml("0.02, 0.02, 0.02", ", stiffness: [500, 500, 500, 0, 0, 0]", 0.2, 1.5);
  auto p = mot::io::loadProblem(writeYaml("adm_stiff.yaml", yaml));
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const Trace t = trace(r.run.log);
  const double settled = t.x[1690] - t.x[0];  // 1.49 s of force: e^−14.9 of the step left
  EXPECT_NEAR(settled, 10.0 / 500.0, 0.05 * 0.02) << "settled at " << settled << " m";
  const double back = t.x[2999] - t.x[0];  // 1.3 s after the release
  EXPECT_LT(std::abs(back), 0.05 * 0.02) << "came back to " << back << " m";
}

TEST(SimAdmittance, KinematicRunReadsIdealSensors) {
  // mot run: no physics; the admittance reads the pushes exactly, so the hand's reference moves at C·F.
  auto p = mot::io::loadProblem(writeYaml("adm_run.yaml", comanYaml("0.002, 0.002, 0.002", "", 0.5, 1.5)));
  const auto r = mot::io::runClosedLoop(p);
  EXPECT_EQ(r.status_counts[0], r.cycles);
  const Trace t = trace(r.log);
  EXPECT_LT(std::abs(t.fx_task[499]), 1e-12);  // before the push
  EXPECT_NEAR(t.fx_task[1500], 10.0, 1e-9);    // the filter settled: the push itself
  EXPECT_NEAR((t.x_ref[2000] - t.x_ref[700]) / 1.3, 0.02, 1e-4 * 0.02);
  EXPECT_NEAR((t.x[2000] - t.x[700]) / 1.3, 0.02, 1e-3 * 0.02);
  EXPECT_NEAR(t.x[2999], t.x[2200], 1e-6);  // released (and the filter decayed): no stiffness, it stays
}

TEST(SimAdmittance, JointAdmittanceOnPandaYieldsToTheServoTorques) {
  const std::string yaml =
      "model:\n"
      "  urdf: " + mot::testing::modelPath("panda/panda.urdf") + "\n"
      "  srdf: " + mot::testing::modelPath("panda/panda.srdf") + "\n"
      "  initial_configuration: {panda_joint2: 0.3, panda_joint4: -1.8, panda_joint6: 1.8}\n"
      "tasks:\n"
      "  Arm: {type: JointAdmittance, lambda: 10, compliance: {arm: 0.02}, stiffness: 200}\n"
      "constraints:\n"
      "  JointLimits: {type: JointLimits}\n"
      "stack: \"Arm << JointLimits\"\n"
      "run:\n"
      "  dt: 0.001\n"
      "  duration: 3.5\n"
      "  external_wrenches:\n"
      "    - {link: panda_hand, force: [0, 0, -30], start: 0.5, duration: 2}\n"
      "sim: {}\n"
      "world: {ground: false}\n";
  auto p = mot::io::loadProblem(writeYaml("adm_joint.yaml", yaml));
  const VectorXd q0 = p.initialConfiguration();
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& log = r.run.log;
  // The quasi-static estimate τ_e = h − τ_servo = Jᵀ F − M q̈ makes the loop a mass-spring-damper (mass c·M,
  // damping 1, stiffness c·k): c = 0.02 rad/(N m s), k = 200 N m/rad keep it overdamped, with c·k = 4/s.
  // At 2.45 s (1.95 s of force): δ = Jᵀ F / k at the configuration reached.
  const int k = 2450;
  auto& model = p.model();
  VectorXd q(model.nq());
  for (int i = 0; i < model.nq(); ++i) q[i] = log.at(k, 1 + i);
  model.setJointPosition(q);
  model.update();
  Eigen::MatrixXd J(6, model.nv());
  model.getJacobian(model.linkId("panda_hand"), J);
  mot::model::Vector6d w;
  w << 0, 0, -30, 0, 0, 0;
  const VectorXd tau = J.transpose() * w;
  for (const char* joint : {"panda_joint2", "panda_joint4", "panda_joint6"}) {
    const int i = model.jointIndexQ(joint);
    const double moved = q[i] - q0[i], expected = tau[model.jointIndexV(joint)] / 200.0;
    EXPECT_NEAR(moved, expected, 0.05 * std::abs(expected) + 1e-3) << joint << ": moved " << moved << " rad";
  }
  // Released at 2.5 s: back within 1 s, to 5 % of the way.
  for (const char* joint : {"panda_joint2", "panda_joint4"}) {
    const int i = model.jointIndexQ(joint);
    EXPECT_LT(std::abs(log.at(3499, 1 + i) - q0[i]), 0.05 * std::abs(log.at(k, 1 + i) - q0[i])) << joint;
  }
}

TEST(SimAdmittance, StandingComanYieldsToAPushAndComesBack) {
  // examples/push_hand.yaml: a 15 N downward push on the left forearm for 1.5 s, K = 500 N/m: the hand gives
  // 3 cm and comes back, COMAN stands, its feet do not slip.
  const std::string path = writeYaml("push_hand.yaml", mot::testing::exampleText("push_hand.yaml"));
  auto p = mot::io::loadProblem(path);
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.fell) << r.fall_reason;
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);
  const auto& log = r.run.log;
  const int z = log.column("LHand_z");
  const double z0 = log.at(0, z);
  EXPECT_NEAR(log.at(1990, z) - z0, -15.0 / 500.0, 0.05 * 0.03);  // settled under the push (1.49 s = 7.5 time constants)
  EXPECT_LT(std::abs(log.at(log.rows() - 1, z) - z0), 0.05 * 0.03);  // back, 1 s after
  for (int i = 0; i < 2; ++i) EXPECT_LT(r.max_slip_mm[i], 1.0) << r.contact_links[static_cast<std::size_t>(i)];
  EXPECT_EQ(r.lift_off_cycles.sum(), 0);
}

TEST(SimAdmittance, AHugeComplianceNeverBreaksAConstraint) {
  // The push of examples/push_hand.yaml with C = 1e50 m/(N s): the admittance asks the hand to run away, the
  // constraints must hold every Optimal cycle. A guard in closed loop for the QP's check on every side (the
  // engine-level regression is tests/qp/qp_scaling_test.cpp: this run passed before that fix too).
  const std::string path = writeYaml(
      "push_hand_huge.yaml", mot::testing::exampleText("push_hand.yaml", {{"compliance: [0.01, 0.01, 0.01", "compliance: [1e50, 1e50, 1e50"},
                                                                           {"duration: 3", "duration: 0.7"}}));
  auto p = mot::io::loadProblem(path);
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  const auto& s = r.run.statistics;
  EXPECT_GT(r.run.status_counts[0], 0);
  EXPECT_LT(s.worst_violation, 1e-6);
  EXPECT_GE(s.joint_closest, -1e-3) << "q index " << s.joint_closest_q;  // no joint past its limit (measured)
  EXPECT_FALSE(r.fell) << r.fall_reason;
}

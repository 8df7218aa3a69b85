// TorqueLimits closed loop on Panda: a fast reach (the hand 18 cm in 0.4 s) under torque limits at 40 % of
// the URDF's. In mot run every cycle's torque, recomputed here from the log with the model's inverse
// dynamics, stays within the limits; without the constraint the same reach needs 1.3 times them. In mot sim
// (model_state: reference, the servos following the IK's own integrated motion) the motion the physics made
// (the simulated trajectory's own inverse dynamics, from its positions' second differences) stays within
// the limits too, and 1.3 times without. From the measured state instead, the loop's motion needs 1.09
// times them: the IK then re-plans from positions that lag the reference by the servo's deflection τ/kp,
// whose changes the torque estimate does not see. The servos' reported actuator forces
// are measured beside: they sit up to 11 % above the rigid-body torque of the same motion (MuJoCo's
// implicit position servo: its force is not the inverse dynamics of the step it makes; an isolated
// constant-acceleration probe of one joint shows 1-10 % either way, with kd and the substeps), and a third
// above the limits without the constraint.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"
#include "mot/io/sim_run.h"

namespace {

using Eigen::VectorXd;

std::string reachYaml(bool torque_limits) {
  const std::string path = ::testing::TempDir() + (torque_limits ? "reach_tl.yaml" : "reach_free.yaml");
  std::ofstream(path)
      << "model:\n"
         "  urdf: " << mot::testing::modelPath("panda/panda.urdf") << "\n"
         "  initial_configuration: {panda_joint2: -0.3, panda_joint4: -2.2, panda_joint6: 1.9, panda_joint7: 0.8}\n"
         "tasks:\n"
         "  Hand: {type: Cartesian, link: panda_hand, lambda: 20}\n"
         "  Posture: {type: Postural, lambda: 2}\n"
         "constraints:\n"
         "  JointLimits: {type: JointLimits}\n"
         "  VelocityLimits: {type: VelocityLimits}\n"
         "  Accel: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}\n"
         "  Torque: {type: TorqueLimits, scale: 0.4, active: " << (torque_limits ? "true" : "false") << "}\n"
         "stack: \"Hand / Posture << Accel << Torque\"\n"
         "run:\n"
         "  dt: 0.001\n"
         "  duration: 1.5\n"
         "  trajectories:\n"
         "    - {task: Hand, offset: [0.1, 0.15, 0.0], start: 0.1, duration: 0.4, profile: minimum_jerk}\n"
         "sim: {kd: 100, model_state: reference}\n"
         "world: {ground: false}\n";
  return path;
}

// max over cycles and joints of |τ_i| / τ_max,i, τ recomputed from the log: M(q_k)(v_k − v_{k−1})/dt + h(q_k, v_{k−1}).
double logLoad(mot::io::LoadedProblem& p, const mot::io::Log& log) {
  auto& m = p.model();
  const int nq = m.nq(), nv = m.nv();
  Eigen::MatrixXd M(nv, nv);
  VectorXd h(nv), q(nq), v(nv), v_prev = VectorXd::Zero(nv);
  double worst = 0.0;
  for (int k = 0; k < log.rows(); ++k) {
    for (int i = 0; i < nq; ++i) q[i] = log.at(k, 1 + i);
    for (int i = 0; i < nv; ++i) v[i] = log.at(k, 1 + nq + i);
    m.setJointPosition(q);
    m.setJointVelocity(v_prev);
    m.update();
    m.getInertiaMatrix(M);
    m.getNonlinearTerms(h);
    const VectorXd tau = M * (v - v_prev) / 1e-3 + h + m.jointDamping().cwiseProduct(v);  // the URDF's damping too
    for (int i = 0; i < 7; ++i) worst = std::max(worst, std::abs(tau[i]) / (0.4 * m.effortMax()[i]));
    v_prev = v;
  }
  return worst;
}

// max |τ_i| / τ_max,i of the simulated motion: τ = M(q_k) a_k + h(q_k, v_k) with a_k, v_k the second and first
// central differences of the logged (measured) positions.
double motionLoad(mot::io::LoadedProblem& p, const mot::io::Log& log) {
  auto& m = p.model();
  const int nq = m.nq(), nv = m.nv();
  const double dt = 1e-3;
  std::vector<VectorXd> Q(static_cast<std::size_t>(log.rows()), VectorXd(nq));
  for (int k = 0; k < log.rows(); ++k)
    for (int i = 0; i < nq; ++i) Q[static_cast<std::size_t>(k)][i] = log.at(k, 1 + i);  // fixed base: q = v layout
  Eigen::MatrixXd M(nv, nv);
  VectorXd h(nv);
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < Q.size(); ++k) {
    m.setJointPosition(Q[k]);
    m.setJointVelocity((Q[k + 1] - Q[k - 1]) / (2 * dt));
    m.update();
    m.getInertiaMatrix(M);
    m.getNonlinearTerms(h);
    const VectorXd tau = M * ((Q[k + 1] - 2 * Q[k] + Q[k - 1]) / (dt * dt)) + h;
    for (int i = 0; i < 7; ++i) worst = std::max(worst, std::abs(tau[i]) / (0.4 * m.effortMax()[i]));
  }
  return worst;
}

double servoLoad(mot::io::LoadedProblem& p, const mot::io::Log& log) {
  double worst = 0.0;
  for (int i = 0; i < 7; ++i) {
    const std::string joint = "panda_joint" + std::to_string(i + 1);
    const int c = log.column("tau_" + joint);
    const double limit = 0.4 * p.model().effortMax()[p.model().jointIndexV(joint)];
    for (int k = 0; k < log.rows(); ++k) worst = std::max(worst, std::abs(log.at(k, c)) / limit);
  }
  return worst;
}

}  // namespace

TEST(SimTorqueLimits, KinematicReachStaysWithinTheLimitsAndExceedsThemWithout) {
  auto with = mot::io::loadProblem(reachYaml(true));
  const auto r = mot::io::runClosedLoop(with);
  EXPECT_EQ(r.status_counts[0], r.cycles);
  EXPECT_LE(logLoad(with, r.log), 1.0 + 1e-6);
  double logged = 0.0;  // the constraint's own estimate, logged
  for (int k = 0; k < r.log.rows(); ++k) logged = std::max(logged, r.log.at(k, r.log.column("Torque_load")));
  EXPECT_NEAR(logged, 1.0, 1e-6);  // the limit is reached: the constraint acts
  // The reach still arrives.
  EXPECT_LT(r.log.at(r.log.rows() - 1, r.log.column("Hand_error")), 1e-4);

  auto without = mot::io::loadProblem(reachYaml(false));
  const auto f = mot::io::runClosedLoop(without);
  EXPECT_EQ(f.status_counts[0], f.cycles);
  const double free_load = logLoad(without, f.log);
  EXPECT_GT(free_load, 1.2) << "the reach should need more than the limits without the constraint";
}

TEST(SimTorqueLimits, ServoTorquesInPhysics) {
  auto with = mot::io::loadProblem(reachYaml(true));
  const auto r = mot::io::runSimulation(with);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);
  auto without = mot::io::loadProblem(reachYaml(false));
  const auto f = mot::io::runSimulation(without);
  ASSERT_TRUE(f.error.empty()) << f.error;
  // The simulated motion's own torques (measured 1.0005 and 1.30).
  const double motion = motionLoad(with, r.run.log), motion_free = motionLoad(without, f.run.log);
  EXPECT_LT(motion, 1.005) << "the simulated motion needs " << motion << " of the limits";
  EXPECT_GT(motion_free, 1.25) << "without the constraint: " << motion_free;
  // The servos' reported forces (measured 1.11 and 1.39).
  const double limited = servoLoad(with, r.run.log), free = servoLoad(without, f.run.log);
  EXPECT_LT(limited, 1.15) << "servo torque " << limited << " of the limit";
  EXPECT_GT(free, 1.3) << "servo torque " << free << " of the limit";
  EXPECT_LT(limited, free - 0.2);
}

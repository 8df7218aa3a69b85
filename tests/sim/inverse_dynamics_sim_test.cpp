// Torque-controlled COMAN in MuJoCo: each cycle the inverse-dynamics solution's torques (x = [q̈ ; w_l ; w_r],
// tests/common/id_problem.h) go to the simulator's motors. Measured: the base's drift, the soles' slip, the
// torques against the URDF limits, the squat's depth and the base's tilt.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "common/id_problem.h"
#include "common/test_utils.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"

using Eigen::VectorXd;
using mot::testing::IdProblem;

namespace {

struct Measured {
  double base_drift = 0, slip = 0, torque_load = 0, com_error = 0, min_base_height = 1e9;
  double max_tilt = 0;    ///< rad: the base's z axis from its initial direction (mot sim's fall test: 0.6)
  double limit_past = 0;  ///< rad: the farthest a joint went past its URDF limit (MuJoCo's soft limit)
  int failed_cycles = 0;
  double final_com_z = 0, start_com_z = 0;
  double diverged_at = -1;  // s, when the simulation blew up (a SimulationError), else −1
};

// `seconds` of closed loop; com_drop(t) lowers the CoM reference (m) with its velocity and acceleration.
Eigen::Vector3d still(double) { return Eigen::Vector3d::Zero(); }

// Failures injected on purpose: every `fail_every`-th cycle (0: none) the solve is treated as failed and x
// is the stack's safe fallback; with `zero_wrenches`, the fallback of a velocity problem (every coordinate
// nearest zero, the wrenches too), for comparison.
struct Failures {
  int fail_every = 0;
  bool zero_wrenches = false;
};

template <class Drop>
Measured run(IdProblem& p, double seconds, Drop com_drop, const mot::sim::Options& o = IdProblem::torqueSimOptions(),
             Failures failures = {}) {
  mot::sim::Simulator sim(mot::testing::modelPath("coman/coman_floating_base.urdf"), {}, o, *p.model);
  const VectorXd q0 = p.model->getJointPosition();
  sim.reset(q0);
  mot::dynamics::InverseDynamics id(p.model, p.contacts);
  const int nv = p.model->nv();
  Eigen::Vector3d c0;
  p.model->getCOM(c0);
  const Eigen::Vector3d base0 = q0.head<3>(), l0 = sim.contactPose(0).translation(), r0 = sim.contactPose(1).translation();
  const Eigen::Vector3d n_l = sim.contactPose(0).linear().col(2), n_r = sim.contactPose(1).linear().col(2);
  Measured m;
  m.start_com_z = c0.z();
  mot::solvers::Ihqp solver;
  VectorXd x = VectorXd::Zero(p.layout.n());
  const int cycles = static_cast<int>(std::lround(seconds / sim.dt()));
  for (int k = 0; k < cycles; ++k) {
    const double t = k * sim.dt();
    if (sim.q()[2] < base0.z() - 0.3) break;  // fallen (or slid off the rocks)
    p.model->setJointPosition(sim.q());
    p.model->setJointVelocity(sim.v());
    p.model->update();
    const Eigen::Vector3d d = com_drop(t);  // drop, its rate, its acceleration (z)
    p.com->setReference(c0 - Eigen::Vector3d(0, 0, d[0]), -Eigen::Vector3d(0, 0, d[1]), -Eigen::Vector3d(0, 0, d[2]));
    p.stack->update();
    if (k == 0) solver = mot::solvers::Ihqp(p.stack->problem(), IdProblem::solverOptions());
    auto status = solver.solve(p.stack->problem(), x);
    if (status != mot::solvers::Status::Optimal) ++m.failed_cycles;
    const bool injected = failures.fail_every > 0 && k % failures.fail_every == failures.fail_every - 1;
    if (injected) status = mot::solvers::Status::IterationLimit;
    p.stack->afterSolve(status, x);  // the safe fallback on a failed cycle
    if (injected && failures.zero_wrenches) p.stack->safeFallback(x);
    id.compute(x.head(nv), x.tail(12));
    sim.setTorque(id.generalizedForces());
    for (int j = 6; j < nv; ++j) m.torque_load = std::max(m.torque_load, std::abs(id.generalizedForces()[j]) / p.model->effortMax()[j]);
    try {
      sim.step();
    } catch (const mot::sim::SimulationError& e) {
      m.diverged_at = e.time();
      break;
    }
    m.base_drift = std::max(m.base_drift, (sim.q().head<2>() - base0.head<2>()).norm());
    const Eigen::Vector3d z = Eigen::Quaterniond(sim.q()[3], sim.q()[4], sim.q()[5], sim.q()[6]).normalized().toRotationMatrix().col(2);
    m.max_tilt = std::max(m.max_tilt, std::acos(std::clamp(z.z(), -1.0, 1.0)));  // q0's base is upright
    for (int i = 7; i < p.model->nq(); ++i)
      m.limit_past = std::max({m.limit_past, sim.q()[i] - p.model->qMax()[i], p.model->qMin()[i] - sim.q()[i]});
    m.min_base_height = std::min(m.min_base_height, sim.q()[2]);
    // Slip: a sole's displacement within its contact plane (not the settling along the normal).
    auto slip = [](const Eigen::Vector3d& d, const Eigen::Vector3d& n) { return (d - n * n.dot(d)).norm(); };
    m.slip = std::max({m.slip, slip(sim.contactPose(0).translation() - l0, n_l), slip(sim.contactPose(1).translation() - r0, n_r)});
    Eigen::Vector3d c;
    p.model->getCOM(c);
    if (t > 0.5) m.com_error = std::max(m.com_error, (c - (c0 - Eigen::Vector3d(0, 0, d[0]))).norm());
    m.final_com_z = c.z();
  }
  return m;
}

}  // namespace

TEST(InverseDynamicsSim, ComanStandsForTenSeconds) {
  IdProblem p;
  const Measured m = run(p, 10.0, still);
  RecordProperty("base_drift_m", std::to_string(m.base_drift));
  RecordProperty("slip_m", std::to_string(m.slip));
  RecordProperty("torque_load", std::to_string(m.torque_load));
  std::printf("stand: base drift %.2e m, slip %.2e m, torque load %.3f, CoM error %.2e m, failed %d, tilt %.2e rad\n",
              m.base_drift, m.slip, m.torque_load, m.com_error, m.failed_cycles, m.max_tilt);
  EXPECT_LT(m.max_tilt, 0.01);
  EXPECT_EQ(m.failed_cycles, 0);
  EXPECT_LT(m.base_drift, 0.01);
  EXPECT_LT(m.slip, 1e-3);
  EXPECT_LE(m.torque_load, 1.0 + 1e-9);
}

// A failed cycle's fallback keeps the last good wrenches (AutoStack::afterSolve): one cycle in ten failed
// on purpose, COMAN still stands as if none had. The velocity fallback (every coordinate nearest zero, the
// wrenches too: τ = h, a free-floating robot's gravity compensation) is measured beside it.
TEST(InverseDynamicsSim, AFailedCycleKeepsTheWeightOnTheFeet) {
  IdProblem held, zeroed;
  const Measured m = run(held, 5.0, still, IdProblem::torqueSimOptions(), {10, false});
  const Measured z = run(zeroed, 5.0, still, IdProblem::torqueSimOptions(), {10, true});
  std::printf("one cycle in ten failed: last good wrenches: base drift %.2e m, lowest base %.3f m, tilt %.2e rad, "
              "slip %.2e m; zero wrenches: base drift %.2e m, lowest base %.3f m, tilt %.2e rad, slip %.2e m\n",
              m.base_drift, m.min_base_height, m.max_tilt, m.slip, z.base_drift, z.min_base_height, z.max_tilt, z.slip);
  RecordProperty("zero_wrenches_lowest_base_m", std::to_string(z.min_base_height));
  EXPECT_EQ(m.failed_cycles, 0);  // only the injected ones
  EXPECT_LT(m.diverged_at, 0.0);
  EXPECT_LT(m.max_tilt, 0.01);
  EXPECT_LT(m.base_drift, 0.01);
  EXPECT_LT(m.slip, 1e-3);
  EXPECT_LE(m.torque_load, 1.0 + 1e-9);
  EXPECT_GT(z.max_tilt, 3 * m.max_tilt);  // what the zero wrenches did (58 mrad against 5 mrad)
}

TEST(InverseDynamicsSim, ComanSquatsIntoItsKneeLimits) {
  // The founding paper's squat under torque control: the CoM reference goes 0.2 m down in 2 s (minimum
  // jerk), deeper than the legs reach with the pelvis upright. The knees arrive at their limit with the CoM
  // about 0.134 m down and stop there; the CoM level then stays unattained and the robot stands still.
  // IdProblem::Options::squat(): the pelvis upright with the soles, the CoM on the legs only, JointLimits.
  // (With the CoM alone at priority, the same reference folded the waist 0.65 rad past its limit and pitched
  // the pelvis 0.95 rad: a fall.)
  IdProblem p(IdProblem::Options::squat());
  const double T = 2.0, D = 0.2;
  auto drop = [&](double t) {
    const double s = std::min(t / T, 1.0);
    const double pos = D * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    const double vel = t < T ? D / T * (30 * s * s - 60 * s * s * s + 30 * std::pow(s, 4)) : 0.0;
    const double acc = t < T ? D / (T * T) * (60 * s - 180 * s * s + 120 * s * s * s) : 0.0;
    return Eigen::Vector3d(pos, vel, acc);
  };
  const Measured m = run(p, 4.0, drop);
  const double knee = p.model->getJointPosition()[p.model->jointIndexQ("LKneeSag")];
  const double knee_max = p.model->qMax()[p.model->jointIndexQ("LKneeSag")];
  std::printf("squat: CoM %.3f -> %.3f m, slip %.2e m, torque load %.3f, failed %d, base tilt %.2e rad, joints past "
              "limits %.2e rad, left knee %.4f (limit %.4f), base drift %.2e m\n",
              m.start_com_z, m.final_com_z, m.slip, m.torque_load, m.failed_cycles, m.max_tilt, m.limit_past, knee,
              knee_max, m.base_drift);
  RecordProperty("com_drop_m", std::to_string(m.start_com_z - m.final_com_z));
  RecordProperty("base_tilt_rad", std::to_string(m.max_tilt));
  EXPECT_EQ(m.failed_cycles, 0);
  EXPECT_LT(m.diverged_at, 0.0);
  EXPECT_NEAR(knee, knee_max - 0.005, 1e-3);  // at JointLimits' bound, 5 mrad inside the URDF's
  EXPECT_LT(m.limit_past, 1e-3);
  EXPECT_GT(m.start_com_z - m.final_com_z, 0.12);  // as deep as the legs go (0.134 m)
  EXPECT_LT(m.max_tilt, 0.02);
  EXPECT_LT(m.slip, 1e-3);  // (the pelvis moves back 2.3 cm over the feet: the squat's own motion)
  EXPECT_LE(m.torque_load, 1.0 + 1e-9);
}

namespace {

// The founding paper's rocks: under each sole a plane, the sole's own (45°), friction μ on both sides of the
// contact (MuJoCo takes the larger of a pair), no ground. The two planes make a V: each passes below the
// other foot. (Boxes under the sole boxes chatter: MuJoCo's box-box contacts jump between corners.)
mot::sim::Options rocks(const IdProblem& p, double mu) {
  mot::sim::Options o = IdProblem::torqueSimOptions();
  o.friction = mu;
  o.world.ground = false;
  o.cone = mot::sim::Cone::Elliptic;
  o.noslip_iterations = 10;
  for (int i = 0; i < 2; ++i) {
    mot::sim::Plane plane;
    plane.name = i == 0 ? "left_rock" : "right_rock";
    p.model->getPose(p.contacts->linkId(i), plane.pose);
    plane.friction = mu;
    o.world.planes.push_back(plane);
  }
  return o;
}

// The paper's pose with the standing pose's bent knees (straight knees make the CoM's height a singular
// direction of the legs, and the loop then asks the knees for more than their torque), on rocks the ankles
// can reach: the paper's 45° puts LAnkLat and RAnkLat 0.17 rad past their ±0.611 rad range, which the
// simulator's joints enforce (they then push the soles along the rocks: 7 mm of slip in 5 s). 0.55 rad (31.5°).
Eigen::VectorXd bentRocksPose() {
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd q = IdProblem::standingPose(*model);
  q[model->jointIndexQ("LAnkLat")] = 0.55;
  q[model->jointIndexQ("RAnkLat")] = -0.55;
  return q;
}

IdProblem::Options rocksController(bool cones) {
  IdProblem::Options o;
  o.mu = 0.5;
  o.cones = cones;
  // The pyramid inscribed in the circular cone: inside MuJoCo's elliptic cone of the same μ.
  o.cone = mot::constraints::force::ConeLinearization::Inscribed;
  return o;
}

}  // namespace

TEST(InverseDynamicsSim, OnTheTwoRocksTheConesKeepTheFeetFromSlipping) {
  IdProblem p(rocksController(true), bentRocksPose());
  const Measured m = run(p, 5.0, still, rocks(p, 0.5));
  std::printf("rocks, cones: slip %.2e m, base drift %.2e m, lowest base %.3f m, failed %d\n", m.slip, m.base_drift,
              m.min_base_height, m.failed_cycles);
  EXPECT_EQ(m.failed_cycles, 0);
  EXPECT_LT(m.diverged_at, 0.0);
  EXPECT_LT(m.slip, 1e-3);
  EXPECT_LT(m.base_drift, 0.01);
}

TEST(InverseDynamicsSim, OnTheTwoRocksWithoutConesTheSameControllerSlips) {
  IdProblem p(rocksController(false), bentRocksPose());
  const Measured m = run(p, 5.0, still, rocks(p, 0.5));
  std::printf("rocks, no cones: slip %.2e m, base drift %.2e m, lowest base %.3f m, failed %d, diverged at %.3f s\n",
              m.slip, m.base_drift, m.min_base_height, m.failed_cycles, m.diverged_at);
  // The minimum-norm wrenches are vertical: |f_t| = f_n in the soles' frames, twice μ. The feet slide down
  // the rocks (and the robot falls between them: the simulation blows up soon after).
  EXPECT_GT(m.slip, 0.05);
}

// Convergence of the robot's velocity IK on random reachable targets, in closed loop (kinematic, dt = 0.01 s,
// 1000 cycles), from random starts:
//   - COMAN: the robot stack of examples/squat.yaml (joint limits with viability and margin, velocity and
//     acceleration limits, the CoM on the legs, the trunk upright), its feet, CoM and wrist (w.r.t. the
//     Waist) targets from a random configuration (base upright at the origin);
//   - Panda: a hand target from a random configuration, under the same kinds of limits.
// A trial converges when every target is met to 1e-3 m and 1e-3 rad after the 1000 cycles; no joint may
// alternate between bounds: no sustained alternation (v flipping sign on four or more consecutive cycles,
// each time jumping by more than 1e-3 rad/s; mot/io/smoothness.h). Single sign blips are counted and printed.
// The draws: start and target joints uniform in the middle 30 % of each joint's range, independently
// (MOT_RANDOM_TARGET_SPAN=0.5 for the middle half); MOT_RANDOM_TARGET_TRIALS=N runs N trials;
// MOT_RANDOM_TARGET_VERBOSE=1 prints each. The paper's stack runs on the same draws, for the record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/smoothness.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"

namespace {

using mot::tasks::velocity::Cartesian;
using mot::tasks::velocity::CoM;

constexpr int kCycles = 1000;

int trials(int fallback) {
  if (const char* n = std::getenv("MOT_RANDOM_TARGET_TRIALS")) return std::atoi(n);
  return fallback;
}
bool verbose() { return std::getenv("MOT_RANDOM_TARGET_VERBOSE") != nullptr; }
// Start and target joints are uniform in the middle `span` of each joint's range (MOT_RANDOM_TARGET_SPAN).
double span() {
  if (const char* s = std::getenv("MOT_RANDOM_TARGET_SPAN")) return std::atof(s);
  return 0.3;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// A squat file at dt = 0.01 s, its gains 50/s → 10/s and 5/s → 1/s (λ·dt = 0.1).
std::string comanAt100Hz(const std::string& example) {
  std::string yaml = mot::testing::exampleText(example, {{"dt: 0.001", "dt: 0.01"}, {"lambda: 5}", "lambda: 1}"}});
  for (std::size_t at; (at = yaml.find("lambda: 50")) != std::string::npos;) yaml.replace(at, 10, "lambda: 10");
  return yaml;
}

// Joints uniform in the middle `span` of their range; the floating base at the neutral pose (upright).
Eigen::VectorXd randomConfiguration(const mot::model::ModelInterface& m, std::mt19937& rng, double span) {
  Eigen::VectorXd q(m.nq());
  m.neutral(q);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = m.isFloatingBase() ? 7 : 0; i < m.nq(); ++i) {
    const double lo = std::max(m.qMin()[i], -3.0), hi = std::min(m.qMax()[i], 3.0);
    q[i] = 0.5 * (lo + hi) + span * (hi - lo) * u(rng);
  }
  return q;
}

double angle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

struct Rate {
  int converged = 0, alternating = 0, n = 0, blips = 0;
};

// One trial: targets from q_target, start at q_start, 1000 cycles of the file's loop (as mot run).
bool trial(const std::string& file, const std::vector<std::string>& cartesian, bool com, std::mt19937& rng,
           int& alternations, int& blips) {
  auto p = mot::io::loadProblem(file);
  auto& m = p.model();
  const Eigen::VectorXd q_target = randomConfiguration(m, rng, span()), q_start = randomConfiguration(m, rng, span());
  m.setJointPosition(q_target);
  m.update();
  for (const auto& name : cartesian) {
    auto t = std::dynamic_pointer_cast<Cartesian>(p.task(name));
    t->resetReference();  // the pose at q_target, zero feed-forward
  }
  if (com) std::dynamic_pointer_cast<CoM>(p.task("CoM"))->resetReference();
  Eigen::VectorXd q = q_start, v = Eigen::VectorXd::Zero(m.nv());
  const int first = m.isFloatingBase() ? 6 : 0;
  mot::io::SmoothnessMeter meter(first, m.nv() - first, 1e-3);
  const double dt = p.run().dt;
  for (int k = 0; k < kCycles; ++k) {
    m.setJointPosition(q);
    p.update();
    p.autoStack().afterSolve(p.solve(v), v);  // the safe fallback on a failed cycle, as mot run
    meter.add(v);
    m.integrate(q, v, dt, q);
  }
  m.setJointPosition(q);
  p.update();
  double position = 0, orientation = 0;
  for (const auto& name : cartesian) {
    const auto t = std::dynamic_pointer_cast<Cartesian>(p.task(name));
    const bool orientation_only = name == "Upright";
    if (!orientation_only) position = std::max(position, (t->pose().translation() - t->reference().translation()).norm());
    orientation = std::max(orientation, angle(t->pose(), t->reference()));
  }
  if (com) position = std::max(position, std::dynamic_pointer_cast<CoM>(p.task("CoM"))->error().norm());
  alternations = meter.sustainedAlternations().sum();
  blips += meter.alternations().sum();
  const bool ok = position <= 1e-3 && orientation <= 1e-3;
  if (verbose()) std::printf("  %s position %.2e m, orientation %.2e rad, alternations %d\n", ok ? "ok" : "NO", position, orientation, alternations);
  return ok;
}

TEST(RandomTargets, ComanRobotStackConvergesOnAtLeast90Percent) {
  // The robot stack as the repository ships it, at dt = 0.01 s, gains 10/s (λ·dt = 0.1).
  const std::string file = writeFile("random_targets_coman.yaml", comanAt100Hz("squat.yaml"));
  std::mt19937 rng(7);
  Rate r;
  r.n = trials(80);
  for (int i = 0; i < r.n; ++i) {
    int alternations = 0;
    r.converged += trial(file, {"LFoot", "RFoot", "Upright", "LWrist", "RWrist"}, true, rng, alternations, r.blips);
    r.alternating += alternations > 0;
  }
  std::printf("COMAN robot stack: %d / %d converged (%.0f %%), %d with a sustained alternation, %d single sign blips in all\n",
              r.converged, r.n, 100.0 * r.converged / r.n, r.alternating, r.blips);
  // The paper's stack (examples/squat_paper.yaml) on the same draws, for the record.
  const std::string paper_file = writeFile("random_targets_coman_paper.yaml", comanAt100Hz("squat_paper.yaml"));
  std::mt19937 rng_paper(7);
  Rate q;
  q.n = r.n;
  for (int i = 0; i < q.n; ++i) {
    int alternations = 0;
    q.converged += trial(paper_file, {"LFoot", "RFoot", "LWrist", "RWrist"}, true, rng_paper, alternations, q.blips);
    q.alternating += alternations > 0;
  }
  std::printf("COMAN paper stack: %d / %d converged (%.0f %%), %d with a sustained alternation, %d single sign blips in all\n",
              q.converged, q.n, 100.0 * q.converged / q.n, q.alternating, q.blips);
  EXPECT_GE(10 * r.converged, 9 * r.n);
  EXPECT_EQ(r.alternating, 0);
}

TEST(RandomTargets, PandaConvergesOnAtLeast95Percent) {
  // The posture is Panda's "ready" pose (its neutral, all zeros, puts joint 4 outside its range).
  const std::string yaml = "model:\n  urdf: " + mot::testing::modelPath("panda/panda.urdf") +
                           "\n  initial_configuration: {panda_joint2: -0.785, panda_joint4: -2.356, panda_joint6: 1.571, "
                           "panda_joint7: 0.785}\n"
                           "tasks:\n"
                           "  Hand: {type: Cartesian, link: panda_hand, lambda: 10}\n"
                           "  Posture: {type: Postural, lambda: 1}\n"
                           "  Smooth: {type: MinimumAcceleration, weight: 1.0e-2}\n"
                           "constraints:\n"
                           "  JointLimits: {type: JointLimits, a_max: 20, margin: 0.02, bound: command}\n"
                           "  VelocityLimits: {type: VelocityLimits}\n"
                           "  AccelerationLimits: {type: AccelerationLimits, a_max: 20, within: [JointLimits, VelocityLimits]}\n"
                           "stack: \"(Hand / (Posture + Smooth)) << JointLimits << VelocityLimits << AccelerationLimits\"\n"
                           "solver: {type: iHQP, regularization: 1.0e-3}\n"
                           "run: {dt: 0.01, duration: 10}\n";
  const std::string file = writeFile("random_targets_panda.yaml", yaml);
  std::mt19937 rng(11);
  Rate r;
  r.n = trials(60);
  for (int i = 0; i < r.n; ++i) {
    int alternations = 0;
    r.converged += trial(file, {"Hand"}, false, rng, alternations, r.blips);
    r.alternating += alternations > 0;
  }
  std::printf("Panda: %d / %d converged (%.0f %%), %d with a sustained alternation, %d single sign blips in all\n", r.converged,
              r.n, 100.0 * r.converged / r.n, r.alternating, r.blips);
  EXPECT_GE(100 * r.converged, 95 * r.n);
  EXPECT_EQ(r.alternating, 0);
}

}  // namespace

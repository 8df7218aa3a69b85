// An inverse-dynamics problem written as YAML (examples/torque_squat.yaml, `variables: inverse_dynamics`) builds
// the same problem as C++ (tests/common/id_problem.cpp's IdProblem(Options::squat()), given the file's
// posture): the same layout, the same matrices and the same solutions to 1e-12 at random states. Plus the
// file's acceleration-level keys and their errors.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/id_problem.h"
#include "common/test_utils.h"
#include "io_test_utils.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"
#include "mot/solvers/ihqp.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/postural.h"

namespace {

const std::string kFile = std::string(MOT_SOURCE_DIR) + "/examples/torque_squat.yaml";

// Loading `path` fails with a message holding every one of `parts`.
void expectFileError(const std::string& path, const std::vector<std::string>& parts) {
  try {
    mot::io::loadProblem(path);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
    return;
  }
  ADD_FAILURE() << path << " loaded without error";
}

// A random state near the standing pose: joints ±0.1 rad around it, velocities N(0, 0.5), base still.
void randomState(const mot::model::ModelInterface& model, std::mt19937& rng, Eigen::VectorXd& q, Eigen::VectorXd& v) {
  std::normal_distribution<double> n(0.0, 1.0);
  q = mot::testing::IdProblem::standingPose(model);
  for (int i = 7; i < model.nq(); ++i) q[i] = std::clamp(q[i] + 0.1 * n(rng), model.qMin()[i], model.qMax()[i]);
  v.setZero(model.nv());
  for (int i = 6; i < model.nv(); ++i) v[i] = 0.5 * n(rng);
}

TEST(IdYamlEquivalence, TheFileBuildsTheCppProblemToTheLastBit) {
  mot::testing::IdProblem cpp(mot::testing::IdProblem::Options::squat());
  auto yaml = mot::io::loadProblem(kFile);  // the file's posture in C++:
  auto posture = std::dynamic_pointer_cast<mot::tasks::acceleration::Postural>(yaml.task("Posture"));
  ASSERT_TRUE(posture);
  cpp.posture->setReference(posture->reference());
  ASSERT_TRUE(yaml.isInverseDynamics());
  EXPECT_STREQ(yaml.variablesName(), "inverse_dynamics");
  EXPECT_TRUE(mot::sameBlocks(yaml.layout().blocks(), cpp.layout.blocks()));
  EXPECT_EQ(yaml.autoStack().n(), 47);
  ASSERT_EQ(yaml.autoStack().levels(), cpp.stack->levels());
  EXPECT_EQ(yaml.levelLabels(), (std::vector<std::string>{"LSole + RSole + Upright", "CoM", "Posture + Forces"}));
  const auto names = yaml.variableNames();
  ASSERT_EQ(names.size(), 47u);
  EXPECT_EQ(names[35], "wrench:l_sole[fx]");

  mot::solvers::Ihqp solver(cpp.stack->problem(), mot::testing::IdProblem::solverOptions());
  std::mt19937 rng(21);
  Eigen::VectorXd q, v, x_yaml, x_cpp;
  int optimal = 0;
  for (int trial = 0; trial < 10; ++trial) {
    randomState(*cpp.model, rng, q, v);
    for (auto* m : {cpp.model.get(), &yaml.model()}) {
      m->setJointPosition(q);
      m->setJointVelocity(v);
    }
    yaml.setTime(0.0);
    yaml.update();
    cpp.model->update();
    cpp.stack->update();
    const auto& a = yaml.problem();
    const auto& b = cpp.stack->problem();
    for (std::size_t l = 0; l < b.levels.size(); ++l) {
      EXPECT_LE((a.levels[l].A - b.levels[l].A).lpNorm<Eigen::Infinity>(), 1e-12) << "level " << l;
      EXPECT_LE((a.levels[l].b - b.levels[l].b).lpNorm<Eigen::Infinity>(), 1e-12) << "level " << l;
      EXPECT_LE((a.levels[l].W - b.levels[l].W).lpNorm<Eigen::Infinity>(), 1e-12) << "level " << l;
    }
    ASSERT_EQ(a.global.rows(), b.global.rows());
    EXPECT_LE((a.global.C - b.global.C).lpNorm<Eigen::Infinity>(), 1e-12);
    const auto status_yaml = yaml.solve(x_yaml);
    const auto status_cpp = solver.solve(b, x_cpp);
    ASSERT_EQ(status_yaml, status_cpp) << "trial " << trial;
    if (status_cpp != mot::solvers::Status::Optimal) continue;
    ++optimal;
    EXPECT_LE((x_yaml - x_cpp).lpNorm<Eigen::Infinity>(), 1e-12 * std::max(1.0, x_cpp.lpNorm<Eigen::Infinity>()))
        << "trial " << trial;
  }
  EXPECT_GE(optimal, 8);
}

TEST(IdYamlEquivalence, TheCoMRampFeedsPositionVelocityAndAcceleration) {
  auto p = mot::io::loadProblem(kFile);
  auto com = std::dynamic_pointer_cast<mot::tasks::acceleration::CoM>(p.task("CoM"));
  ASSERT_TRUE(com);
  p.setTime(0.0);
  const Eigen::Vector3d c0 = com->reference();
  // Mid-ramp (start 0.5 s, 4 s long, 0.2 m down): s, ṡ and s̈ of the minimum-jerk profile, by its own formula.
  const double t = 1.7, T = 4.0, sigma = (t - 0.5) / T;
  const double s = 10 * std::pow(sigma, 3) - 15 * std::pow(sigma, 4) + 6 * std::pow(sigma, 5);
  const double sd = (30 * sigma * sigma - 60 * std::pow(sigma, 3) + 30 * std::pow(sigma, 4)) / T;
  const double sdd = (60 * sigma - 180 * sigma * sigma + 120 * std::pow(sigma, 3)) / (T * T);
  p.setTime(t);
  EXPECT_NEAR(com->reference()[2], c0[2] - 0.2 * s, 1e-12);
  // With K_p = K_d = 0, b = c̈_ref − J̇v: at v = 0 (J̇v = 0) b is the feed-forward acceleration; with K_d alone,
  // b − c̈_ref = K_d ċ_ref at rest.
  com->setGains(0.0, 0.0);
  p.update();
  EXPECT_NEAR(com->b()[2], -0.2 * sdd, 1e-12);
  com->setGains(0.0, 1.0);
  p.update();
  EXPECT_NEAR(com->b()[2], -0.2 * sdd - 0.2 * sd, 1e-12);
  // The ramp's acceleration is the derivative of its rate (central differences).
  const double h = 1e-6;
  const mot::io::Ramp ramp = p.run().trajectories.at(0);
  double rate = 0, acc = 0, rp = 0, rm = 0;
  ramp.evaluate(t, rate, acc);
  ramp.evaluate(t + h, rp);
  ramp.evaluate(t - h, rm);
  EXPECT_NEAR(acc, (rp - rm) / (2 * h), 1e-6);
}

TEST(IdYamlEquivalence, MotRunIntegratesTheSolutionsAccelerationsOnTheIdealRobot) {
  auto p = mot::io::loadProblem(kFile);
  const auto r = mot::io::runClosedLoop(p);
  const auto& log = r.log;
  ASSERT_EQ(log.rows(), p.run().cycles());
  EXPECT_EQ(r.status_counts[0], r.cycles);
  // The CoM on its ramp (the model's CoM, as the task reads it) until the knees reach their bound (the
  // JointLimits margin inside the URDF's), then as deep as the legs go, below a reference out of reach.
  auto& m = p.model();
  const int cz = log.column("CoM_z"), rz = log.column("CoM_ref_z"), lk = log.column("q_LKneeSag");
  const double knee_bound = m.qMax()[m.jointIndexQ("LKneeSag")] - 0.005;
  double worst = 0.0;
  int arrival = -1;
  for (int k = 0; k < log.rows() && arrival < 0; ++k) {
    if (log.at(k, lk) > knee_bound - 0.02) arrival = k;  // braking (at 20 rad/s²) begins
    worst = std::max(worst, std::abs(log.at(k, cz) - log.at(k, rz)));
  }
  ASSERT_GT(arrival, 0);
  EXPECT_LT(worst, 1e-4);
  const int last = log.rows() - 1;
  EXPECT_NEAR(log.at(last, lk), knee_bound, 1e-6);
  EXPECT_GT(log.at(0, cz) - log.at(last, cz), 0.12);
  EXPECT_GT(log.at(last, cz) - log.at(last, rz), 0.05);
  // The feet stay where they were: the model's soles at the final q against the initial ones.
  m.setJointPosition(p.initialConfiguration());
  m.update();
  const Eigen::Vector3d l0 = m.getPose("l_sole").translation(), r0 = m.getPose("r_sole").translation();
  m.setJointPosition(r.q_final);
  m.update();
  EXPECT_LT((m.getPose("l_sole").translation() - l0).norm(), 1e-4);
  EXPECT_LT((m.getPose("r_sole").translation() - r0).norm(), 1e-4);
  // Joint limits at every cycle (JointLimits' viability at 20 rad/s²), and every solution within its constraints.
  double past = 0.0, violation = 0.0;
  const int vc = log.column("violation");
  for (int k = 0; k < log.rows(); ++k) {
    for (int i = 7; i < m.nq(); ++i) past = std::max({past, log.at(k, 1 + i) - m.qMax()[i], m.qMin()[i] - log.at(k, 1 + i)});
    violation = std::max(violation, log.at(k, vc));
  }
  EXPECT_LT(past, 1e-6);
  EXPECT_LT(violation, 1e-9);
  EXPECT_EQ(r.smoothness.sustainedAlternations().sum(), 0);
  const std::string summary = mot::io::summarize(p, r);
  EXPECT_NE(summary.find("inverse-dynamics problem"), std::string::npos) << summary;
}

TEST(IdYamlEquivalence, AccelerationKeysAndTheirErrors) {
  auto file = [](const std::string& name, const std::string& body) {
    return mot::io::testing::writeYaml(name, "model: {urdf: @COMAN@}\n" + body);
  };
  // Inverse dynamics needs the contacts (its wrench blocks).
  expectFileError(
      file("id_no_contacts.yaml", "variables: inverse_dynamics\ntasks: {C: {type: CoM}}\nstack: C\n"),
      {"variables", "needs a contacts section"});
  // An unknown layout name, with the closest.
  expectFileError(
      file("id_bad_variables.yaml", "variables: inverse_dynamic\ncontacts: {links: [l_sole]}\ntasks: {C: {type: CoM}}\nstack: C\n"),
      {"variables", "inverse_dynamics"});
  // A velocity-only type is not an acceleration task (suggestions from the acceleration family).
  expectFileError(
      file("id_velocity_type.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\ntasks: {G: {type: Manipulability}}\nstack: G\n"),
      {"tasks.G.type", "acceleration task"});
  // A contact on a link not in the model.
  expectFileError(
      file("id_bad_link.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\ntasks: {S: {type: Contact, link: l_sol}}\nstack: S\n"),
      {"tasks.S.link", "l_sole"});
  // Negative gains.
  expectFileError(
      file("id_bad_gain.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\ntasks: {C: {type: CoM, kp: -1}}\n"
           "constraints: {D: {type: DynamicFeasibility}}\nstack: C << D\n"),
      {"tasks.C.kp", "gain"});
  // Without the dynamics the stack is refused by name (AutoStack's check).
  expectFileError(
      file("id_no_dynamics.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole, r_sole]}\ntasks: {C: {type: CoM}}\nstack: C\n"),
      {"DynamicFeasibility"});
  // kp and kd reach the task; JointLimits and VelocityLimits need a period.
  auto ok = mot::io::loadProblem(file(
      "id_gains.yaml",
      "variables: inverse_dynamics\ncontacts: {links: [l_sole, r_sole]}\n"
      "tasks: {C: {type: CoM, kp: 49, kd: 3}, P: {type: Postural, kp: 16}, H: {type: Cartesian, link: l_wrist, base_link: Waist,"
      " offset: [0, 0, 0.1], body_frame: true}}\n"
      "constraints: {D: {type: DynamicFeasibility}, J: {type: JointLimits, a_max: 20}, V: {type: VelocityLimits},"
      " T: {type: TorqueLimits, scale: 0.5}}\n"
      "stack: C / H / P << D << J << V << T\nrun: {dt: 0.002}\n"));
  auto com = std::dynamic_pointer_cast<mot::tasks::acceleration::AccelerationTask>(ok.task("C"));
  auto posture = std::dynamic_pointer_cast<mot::tasks::acceleration::AccelerationTask>(ok.task("P"));
  ASSERT_TRUE(com && posture);
  EXPECT_EQ(com->kp(), 49.0);
  EXPECT_EQ(com->kd(), 3.0);
  EXPECT_EQ(posture->kd(), 8.0);  // 2 √16
  // The Cartesian keys of both families (mot/tasks/frame_feature.h): the point, the rows' frame, and the
  // reference on the point.
  auto hand = std::dynamic_pointer_cast<mot::tasks::acceleration::Cartesian>(ok.task("H"));
  ASSERT_TRUE(hand);
  EXPECT_EQ(hand->offset(), Eigen::Vector3d(0, 0, 0.1));
  EXPECT_TRUE(hand->isBodyFrame());
  EXPECT_LT((hand->reference().translation() - hand->pose().translation()).norm(), 1e-12);
  ok.update();
  Eigen::VectorXd x;
  EXPECT_EQ(ok.solve(x), mot::solvers::Status::Optimal);
  expectFileError(
      file("id_no_dt.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\ntasks: {C: {type: CoM}}\n"
           "constraints: {D: {type: DynamicFeasibility}, J: {type: JointLimits, a_max: 20}}\nstack: C << D << J\n"),
      {"constraints.J", "dt"});
  // disabled_joints masks an acceleration task's q̈ columns; a wrench task has no joint columns.
  expectFileError(
      file("id_masked_wrenches.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\n"
           "tasks: {F: {type: Regularization, disabled_joints: [WaistSag]}}\n"
           "constraints: {D: {type: DynamicFeasibility}}\nstack: F << D\n"),
      {"tasks.F.disabled_joints", "wrench:l_sole"});
  auto masked = mot::io::loadProblem(file(
      "id_masked_com.yaml",
      "variables: inverse_dynamics\ncontacts: {links: [l_sole, r_sole]}\n"
      "tasks: {C: {type: CoM, disabled_joints: [WaistSag, LShSag]}}\n"
      "constraints: {D: {type: DynamicFeasibility}}\nstack: C << D\n"));
  masked.update();
  const auto& A = masked.problem().levels[0].A;  // the placed CoM: its q̈ columns first
  const auto& model = masked.model();
  for (const char* joint : {"WaistSag", "LShSag"}) EXPECT_EQ(A.col(model.jointIndexV(joint)).norm(), 0.0) << joint;
  EXPECT_GT(A.col(model.jointIndexV("LKneeSag")).norm(), 0.0);
  // Joint-limit margins: the bound inside the URDF's, and the key checked.
  auto margin = mot::io::loadProblem(file(
      "id_margin.yaml",
      "variables: inverse_dynamics\ncontacts: {links: [l_sole, r_sole]}\ntasks: {C: {type: CoM}}\n"
      "constraints: {D: {type: DynamicFeasibility}, J: {type: JointLimits, a_max: 20, margin: 0.01}}\n"
      "stack: C << D << J\nrun: {dt: 0.001}\n"));
  auto limits = std::dynamic_pointer_cast<mot::constraints::acceleration::JointLimits>(margin.constraint("J"));
  ASSERT_TRUE(limits);
  const int knee = margin.model().jointIndexQ("LKneeSag");
  EXPECT_NEAR(limits->upperLimits()[knee], margin.model().qMax()[knee] - 0.01, 1e-15);
  EXPECT_NEAR(limits->lowerLimits()[knee], margin.model().qMin()[knee] + 0.01, 1e-15);
  expectFileError(
      file("id_bad_margin.yaml",
           "variables: inverse_dynamics\ncontacts: {links: [l_sole]}\ntasks: {C: {type: CoM}}\n"
           "constraints: {D: {type: DynamicFeasibility}, J: {type: JointLimits, a_max: 20, margin: -1}}\n"
           "stack: C << D << J\nrun: {dt: 0.001}\n"),
      {"constraints.J.margin", ">= 0"});
}

}  // namespace

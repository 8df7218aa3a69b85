// mot::sim::Simulator and the closed loop in MuJoCo's physics (mot/io/sim_run.h): COMAN stands on its URDF
// foot boxes with its weight on the ground, the robot squat runs without falling, slipping or chattering,
// and every bad input or fault is named.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/io/sim_run.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"

namespace {

using Eigen::VectorXd;

std::string comanPath() { return mot::testing::modelPath("coman/coman_floating_base.urdf"); }

std::shared_ptr<mot::model::ModelInterface> coman() { return mot::model::loadModel(comanPath()); }

// The crouched start of the squat examples (knees 1 rad).
VectorXd crouched(const mot::model::ModelInterface& m) {
  VectorXd q(m.nq());
  m.neutral(q);
  for (const char* j : {"LKneeSag", "RKneeSag"}) q[m.jointIndexQ(j)] = 1.0;
  for (const char* j : {"LHipSag", "RHipSag", "LAnkSag", "RAnkSag"}) q[m.jointIndexQ(j)] = -0.5;
  return q;
}

std::string writeYaml(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

void expectThrowsWith(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one with '" << part << "'";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(Simulator, ComanStandsWithItsWeightOnTheGround) {
  auto m = coman();
  mot::sim::Options o;
  o.contact_links = {"l_sole", "r_sole"};
  mot::sim::Simulator sim(comanPath(), {}, o, *m);
  const VectorXd q0 = crouched(*m);
  sim.reset(q0);
  EXPECT_EQ(sim.skippedMeshes(), 30);  // COMAN's collision meshes; its feet are boxes
  const Eigen::Vector3d l0 = sim.contactPose(0).translation(), r0 = sim.contactPose(1).translation();
  EXPECT_NEAR(sim.groundHeight(), l0.z(), 1e-9);  // the ground under the soles
  double fz = 0, fx = 0;
  int samples = 0;
  for (int k = 0; k < 2000; ++k) {
    sim.setReference(q0, VectorXd::Zero(m->nv()));
    sim.step();
    ASSERT_TRUE(sim.q().allFinite());
    if (k >= 1500) {
      for (int i = 0; i < 2; ++i) {
        // World vertical force: the sole frames stay level, so the local z is the world's.
        fz += sim.contactWrench(i)[2];
        fx += sim.contactWrench(i)[0];
      }
      ++samples;
    }
  }
  const double weight = m->getMass() * 9.81;
  EXPECT_NEAR(fz / samples, weight, 0.005 * weight);  // the soles carry the robot, to 0.5 %
  EXPECT_NEAR(fx / samples, 0.0, 0.01 * weight);
  EXPECT_TRUE(sim.inContact(0) && sim.inContact(1));
  EXPECT_LT((sim.contactPose(0).translation() - l0).head<2>().norm(), 1e-3);
  EXPECT_LT((sim.contactPose(1).translation() - r0).head<2>().norm(), 1e-3);
  EXPECT_NEAR(sim.time(), 2.0, 1e-9);
  // The servos hold the crouch within a few mrad (the knees carry the load).
  for (int i = 7; i < m->nq(); ++i) EXPECT_LT(std::abs(sim.q()[i] - q0[i]), 0.02) << m->jointNames()[i - 6];
}

TEST(Simulator, FootSizeBoxesCarryTheRobotToo) {
  auto m = coman();
  mot::sim::Options o;
  o.contact_links = {"l_sole", "r_sole"};
  o.foot_size = Eigen::Vector2d(0.2, 0.1);
  mot::sim::Simulator sim(comanPath(), {}, o, *m);
  sim.reset(crouched(*m));
  for (int k = 0; k < 500; ++k) {
    sim.setReference(crouched(*m), VectorXd::Zero(m->nv()));
    sim.step();
  }
  EXPECT_NEAR(sim.contactWrench(0)[2] + sim.contactWrench(1)[2], m->getMass() * 9.81, 0.05 * m->getMass() * 9.81);
  EXPECT_NE(sim.mjcf().find("l_sole_sole"), std::string::npos);
}

TEST(Simulator, BadInputAndFaultsAreNamed) {
  auto m = coman();
  mot::sim::Options o;
  o.contact_links = {"l_sol"};
  expectThrowsWith([&] { mot::sim::Simulator(comanPath(), {}, o, *m); }, "l_sole");  // a suggestion
  o.contact_links = {"l_wrist"};
  expectThrowsWith([&] { mot::sim::Simulator(comanPath(), {}, o, *m); }, "contact link 'l_wrist' has no collision geometry");
  o.contact_links = {};
  o.kp = VectorXd::Constant(3, 1.0);
  expectThrowsWith([&] { mot::sim::Simulator(comanPath(), {}, o, *m); }, "kp and kd must have size nv");
  o.kp.resize(0);
  o.world.boxes.push_back({"rock", Eigen::Vector3d(1, -1, 1), Eigen::Isometry3d::Identity(), 1.0});
  expectThrowsWith([&] { mot::sim::Simulator(comanPath(), {}, o, *m); }, "world box 'rock'");
  o.world.boxes.clear();
  o.substeps = 0;
  expectThrowsWith([&] { mot::sim::Simulator(comanPath(), {}, o, *m); }, "substeps");
  o.substeps = 2;
  auto panda = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  expectThrowsWith([&] { mot::sim::Simulator(comanPath(), {}, o, *panda); }, "nq/nv");

  mot::sim::Simulator sim(comanPath(), {}, o, *m);
  expectThrowsWith([&] { sim.reset(VectorXd::Zero(3)); }, "size nq");
  VectorXd bad = crouched(*m);
  bad[10] = std::nan("");
  expectThrowsWith([&] { sim.setReference(bad, VectorXd::Zero(m->nv())); }, "must be finite");

  // A diverging simulation stops with the time and the joint.
  o.max_velocity = 1e-3;
  mot::sim::Simulator fragile(comanPath(), {}, o, *m);
  fragile.reset(crouched(*m));
  try {
    for (int k = 0; k < 100; ++k) fragile.step();
    FAIL() << "no divergence reported";
  } catch (const mot::sim::SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation diverged at t = "), std::string::npos) << e.what();
    EXPECT_FALSE(e.joint().empty());
    EXPECT_GT(e.time(), 0.0);
  }
}

TEST(Simulator, ModelMujocoRefusesIsNamed) {
  // A collision cylinder of zero length and radius: MuJoCo refuses the scene, the control model is fine.
  const std::string urdf = ::testing::TempDir() + "zero_cylinder.urdf";
  std::ofstream(urdf) << "<robot name=\"r\"><link name=\"base\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" "
                         "iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
                         "<link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" "
                         "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry><cylinder radius=\"0\" "
                         "length=\"0\"/></geometry></collision></link>"
                         "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
                         "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint></robot>";
  auto m = mot::model::loadModel(urdf);
  expectThrowsWith([&] { mot::sim::Simulator(urdf, {}, {}, *m); }, "simulation scene");
}

TEST(Simulator, RobotSquatStandsSmoothAndTracks) {
  auto p = mot::io::loadProblem(MOT_SOURCE_DIR "/examples/squat.yaml");
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.fell) << r.fall_reason;
  ASSERT_EQ(r.run.log.rows(), r.run.cycles);
  EXPECT_EQ(r.run.status_counts[0], r.run.cycles);  // every cycle Optimal
  ASSERT_EQ(r.contact_links.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(r.max_slip_mm[i], 1.0) << r.contact_links[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.lift_off_cycles[i], 0) << r.contact_links[static_cast<std::size_t>(i)];
  }
  EXPECT_LE(r.max_tracking.maxCoeff(), 0.02);
  const auto& m = p.model();
  EXPECT_LE(r.run.smoothness.maxDv().maxCoeff(), 20.0 * p.run().dt + 1e-9);  // a_max·dt
  EXPECT_EQ(r.run.smoothness.alternations().sum(), 0);
  // The measured knees never pass their URDF limit; the wrists hold within 1 cm of their reference.
  const auto& log = r.run.log;
  for (const char* knee : {"q_LKneeSag", "q_RKneeSag"}) {
    const int c = log.column(knee);
    const double limit = m.qMax()[m.jointIndexQ(std::string(knee).substr(2))];
    for (int k = 0; k < log.rows(); ++k) ASSERT_LE(log.at(k, c), limit) << knee << " at t = " << log.at(k, 0);
  }
  for (const char* wrist : {"LWrist_error", "RWrist_error"}) {
    const int c = log.column(wrist);
    for (int k = 0; k < log.rows(); ++k) ASSERT_LE(log.at(k, c), 0.01) << wrist << " at t = " << log.at(k, 0);
  }
  // The contact wrenches carry the robot once it has settled.
  const int lz = log.column("l_sole_fz"), rz = log.column("r_sole_fz");
  EXPECT_NEAR(log.at(log.rows() - 1, lz) + log.at(log.rows() - 1, rz), m.getMass() * 9.81, 0.1 * m.getMass() * 9.81);
}

// A file's contact link the scene cannot make a contact of is blamed on its entry (file:line:column, key):
// the simulator's refusal came without them.
TEST(Simulator, AFileContactLinkWithoutGeometryIsNamedWhereTheFileListsIt) {
  std::string yaml = mot::testing::exampleText("squat.yaml");
  yaml.replace(yaml.find("contacts: [l_sole, r_sole]"), 26, "contacts: [l_sole, l_wrist]");
  const std::string path = writeYaml("wrist_contact.yaml", yaml);
  auto p = mot::io::loadProblem(path);
  try {
    mot::io::runSimulation(p);
    ADD_FAILURE() << "no error";
  } catch (const mot::io::FileError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.key(), "sim.contacts[1]");
    EXPECT_EQ(e.line(), 1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + yaml.find("l_wrist]"), '\n')));
    EXPECT_NE(e.reason().find("contact link 'l_wrist' has no collision geometry"), std::string::npos) << e.what();
  }
}

TEST(Simulator, FallsAndDivergenceStopTheRunAndKeepTheLog) {
  const std::string yaml = mot::testing::exampleText("squat.yaml");
  // Limp servos: the robot collapses.
  std::string limp = yaml;
  limp.replace(limp.find("kp: 3000"), 8, "kp: 0");
  limp.replace(limp.find("kd: 30"), 6, "kd: 0.1");
  auto p = mot::io::loadProblem(writeYaml("limp.yaml", limp));
  const auto r = mot::io::runSimulation(p);
  EXPECT_TRUE(r.fell);
  EXPECT_GT(r.fall_time, 0.0);
  EXPECT_LT(r.run.log.rows(), r.run.cycles);  // stopped at the fall (sim.fall.stop defaults to true)
  EXPECT_GT(r.run.log.rows(), 0);
  EXPECT_NE(mot::io::summarizeSimulation(p, r).find("FELL at t = "), std::string::npos);
  // A velocity bound no motion can respect: diverged, named, the log kept up to there.
  std::string fragile = yaml;
  fragile.replace(fragile.find("  substeps: 2"), 13, "  substeps: 2\n  max_velocity: 1.0e-3");
  auto q = mot::io::loadProblem(writeYaml("fragile.yaml", fragile));
  const auto d = mot::io::runSimulation(q);
  EXPECT_NE(d.error.find("simulation diverged at t = "), std::string::npos) << d.error;
  EXPECT_GT(d.run.log.rows(), 0);
  EXPECT_LT(d.run.log.rows(), d.run.cycles);
}

TEST(Simulator, YamlErrorsAreNamed) {
  const std::string yaml = mot::testing::exampleText("squat.yaml");
  auto expectFileError = [&](const std::string& from, const std::string& to, const std::string& part) {
    std::string text = yaml;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    expectThrowsWith([&] { mot::io::loadProblem(writeYaml("bad_sim.yaml", text)); }, part);
  };
  expectFileError("  substeps: 2", "  substep: 2", "did you mean 'substeps'");
  expectFileError("  substeps: 2", "  substeps: 0", "sim.substeps");
  expectFileError("contacts: [l_sole, r_sole]", "contacts: [l_sole, r_sol]", "r_sole");
  expectFileError("  kp: 3000 ", "  kp: {default: 3000, LKnee: 10}", "LKneeSag");
  expectFileError("  kp: 3000 ", "  kp: -1 ", "sim.kp");
  expectFileError("sim:", "world: {boxes: [{name: rock, size: [1, 1]}]}\nsim:", "world.boxes[0].size");
  expectFileError("sim:", "world: {ground: {height: high}}\nsim:", "world.ground.height");
  // The robot's file: a URDF or an MJCF, one of them; base names an MJCF's body.
  expectFileError("model:\n", "model:\n  mjcf: ../g1.xml\n", "urdf: FILE or mjcf: FILE (one of them)");
  expectFileError("  urdf: ", "  mjcf: ", "an MJCF file ends in .xml");
  expectFileError("model:\n", "model:\n  base: pelvis\n", "base names an MJCF scene's robot body");
  expectFileError("model:\n", "model:\n  urdff: x\n", "did you mean 'urdf'");
}

TEST(Simulator, AnMjcfRobotKeepsItsOwnPhysics) {
  // Menagerie's G1 scene: the file's joint damping, armature and friction are the physics'; its floor gives way
  // to the world section's ground, its actuators to MoT's servos (one per joint).
  const std::string scene = mot::testing::modelPath("menagerie/unitree_g1/scene.xml");
  auto g1 = mot::model::loadModel(scene);
  mot::sim::Options o;
  o.contact_links = {"left_foot", "right_foot"};  // sites
  mot::sim::Simulator sim(scene, {}, o, *g1);
  const auto* m = sim.mujocoModel();
  EXPECT_EQ(m->nu, g1->nv() - 6);
  const int knee = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "left_knee_joint")];
  EXPECT_EQ(m->dof_damping[knee], 0.5);
  EXPECT_EQ(m->dof_armature[knee], 0.01);
  EXPECT_EQ(m->dof_frictionloss[knee], 0.1);
  EXPECT_LT(mj_name2id(m, mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "mot_ground"), 0);
  // The servos saturate at the file's motor ranges (the model's effortMax).
  EXPECT_EQ(g1->effortMax()[g1->jointIndexV("left_knee_joint")], 139.0);
  const int servo = mj_name2id(m, mjOBJ_ACTUATOR, "servo_left_knee_joint");
  ASSERT_GE(servo, 0);
  EXPECT_EQ(m->actuator_forcerange[2 * servo + 1], 139.0);
  // Contact links may be sites: the wrench is reported in the site's frame.
  Eigen::VectorXd q(g1->nq());
  g1->neutral(q);
  g1->setJointPosition(q);
  g1->update();
  sim.reset(q);
  EXPECT_NEAR((sim.contactPose(0).translation() - g1->getPose("left_foot").translation()).norm(), 0.0, 1e-9);
  mot::testing::expectInvalidArgument([&] {
    mot::sim::Options bad;
    bad.contact_links = {"left_fot"};
    mot::sim::Simulator s(scene, {}, bad, *g1);
  }, "left_foot");
}

TEST(Simulator, ModelFromTheIntegratedReferenceAlsoStands) {
  // sim.model_state: reference: the controller never sees the measured state (open loop on the servos).
  const std::string yaml = mot::testing::exampleText("squat.yaml", {{"  substeps: 2", "  substeps: 2\n  model_state: reference"},
                                                                     {"duration: 5", "duration: 3"}});
  auto p = mot::io::loadProblem(writeYaml("reference_state.yaml", yaml));
  EXPECT_EQ(p.sim().model_state, mot::io::SimSettings::ModelState::Reference);
  const auto r = mot::io::runSimulation(p);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.max_slip_mm.maxCoeff(), 1.0);
  EXPECT_LE(r.max_tracking.maxCoeff(), 0.02);
  // The log's q is the reference the model was given: it equals the servo command of the cycle before.
  const auto& log = r.run.log;
  const int q = log.column("q_LKneeSag"), ref = log.column("qref_LKneeSag");
  for (int k = 1; k < log.rows(); ++k) ASSERT_NEAR(log.at(k, q), log.at(k - 1, ref), 1e-12);
}

TEST(Simulator, ServoGainsPerJointAndSrdfGroup) {
  const std::string yaml = mot::testing::exampleText(
      "squat.yaml", {{"  urdf: ", "  srdf: " + mot::testing::modelPath("coman/coman_floating_base.srdf") + "\n  urdf: "},
                     {"  kp: 3000 ", "  kp: {default: 2000, left_arm: 300, LWrj1: 100} "}});
  auto p = mot::io::loadProblem(writeYaml("group_gains.yaml", yaml));
  const auto& m = p.model();
  const Eigen::VectorXd& kp = p.sim().options.kp;
  ASSERT_EQ(kp.size(), m.nv());
  for (const char* j : {"LShSag", "LShLat", "LShYaw", "LElbj", "LForearmPlate", "LWrj2"}) EXPECT_EQ(kp[m.jointIndexV(j)], 300.0) << j;
  EXPECT_EQ(kp[m.jointIndexV("LWrj1")], 100.0);  // the joint's own entry wins over its group's
  for (const char* j : {"RShSag", "LKneeSag", "WaistYaw"}) EXPECT_EQ(kp[m.jointIndexV(j)], 2000.0) << j;
  EXPECT_EQ(p.sim().options.kd[m.jointIndexV("LKneeSag")], 30.0);
  // An unknown name (neither a joint nor a group) is named with suggestions.
  const std::string bad = mot::testing::exampleText("squat.yaml", {{"  kp: 3000 ", "  kp: {left_armm: 300} "}});
  try {
    mot::io::loadProblem(writeYaml("bad_group.yaml", bad));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sim.kp.left_armm"), std::string::npos) << e.what();
  }
}

namespace {

// A binary STL box of extents `size` centred at the mesh origin.
std::string writeBoxStl(const std::string& name, const Eigen::Vector3d& size) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream out(path, std::ios::binary);
  char header[80] = "box";
  out.write(header, 80);
  const int tris[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                           {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const std::uint32_t n = 12;
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float f[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(((t[k] >> c) & 1 ? 0.5 : -0.5) * size[c]);
    out.write(reinterpret_cast<const char*>(f), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return path;
}

const char* kInertial = R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";

}  // namespace

TEST(Simulator, JointRangesDampingAndFrictionAreThePhysicsOfTheUrdf) {
  // A fixed-base pendulum mounted 1 m up, range ±0.5 rad, damping 2 N m s/rad, friction 0.3 N m, effort 10 N m.
  const std::string urdf = writeYaml("pendulum.urdf", std::string(R"(<robot name="pendulum">
  <link name="world"/>
  <link name="mount">)") + kInertial + R"(</link>
  <link name="arm">)" + kInertial + R"(<collision><origin xyz="0 0 -0.25"/><geometry><box size="0.05 0.05 0.5"/></geometry></collision></link>
  <joint name="fix" type="fixed"><parent link="world"/><child link="mount"/><origin xyz="0 0 1"/></joint>
  <joint name="swing" type="revolute"><parent link="mount"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="10" velocity="5"/><dynamics damping="2" friction="0.3"/></joint>
</robot>)");
  auto m = mot::model::loadModel(urdf);
  mot::sim::Options o;
  mot::sim::Simulator sim(urdf, {}, o, *m);
  const auto* mj = sim.mujocoModel();
  EXPECT_EQ(mj->jnt_limited[0], 1);
  EXPECT_EQ(mj->jnt_range[0], -0.5);
  EXPECT_EQ(mj->jnt_range[1], 0.5);
  EXPECT_EQ(mj->dof_damping[0], 2.0);
  EXPECT_EQ(mj->dof_frictionloss[0], 0.3);
  EXPECT_NEAR(mj->dof_armature[0], o.armature, 1e-15);
  // A fixed base is welded where the URDF mounts it, with no ground unless asked.
  EXPECT_EQ(sim.mjcf().find("mot_ground"), std::string::npos);
  // The servo asks for 1.5 rad: the physics stops the arm at its range (MuJoCo's soft limit: within 0.02 rad).
  VectorXd q(1), v = VectorXd::Zero(1);
  q << 0.0;
  sim.reset(q);
  double highest = 0;
  for (int k = 0; k < 2000; ++k) {
    q[0] = std::min(1.5, 1e-3 * k);
    sim.setReference(q, v);
    sim.step();
    highest = std::max(highest, sim.q()[0]);
  }
  std::printf("servo asked 1.5 rad, the arm reached %.4f rad (range 0.5)\n", highest);
  EXPECT_LT(highest, 0.52);
  EXPECT_GT(highest, 0.45);
  // Asked for, the ground is below the mount even where the robot's geometry hangs higher.
  mot::sim::Options grounded;
  grounded.world.ground = true;
  mot::sim::Simulator with(urdf, {}, grounded, *m);
  q[0] = 0.0;
  with.reset(q);
  EXPECT_NEAR(with.groundHeight(), 0.5, 1e-9);  // the arm box's bottom, 1 − 0.5 m, under the mount
}

TEST(Simulator, AMeshCollidesAsItsHullAndTheGroundStartsUnderIt) {
  // A free block whose only geometry is a 0.3 × 0.2 × 0.1 m STL box, dropped from rest: it rests on the ground
  // placed under its lowest vertex, carrying its weight, neither sinking nor bouncing.
  const std::string stl = writeBoxStl("block.stl", Eigen::Vector3d(0.3, 0.2, 0.1));
  const std::string urdf = writeYaml("block.urdf", std::string(R"(<robot name="block">
  <link name="world"/>
  <link name="block">)") + kInertial + R"(<collision><origin xyz="0 0 0.05"/><geometry><mesh filename=")" + stl + R"("/></geometry></collision></link>
  <joint name="free" type="floating"><parent link="world"/><child link="block"/></joint>
</robot>)");
  auto m = mot::model::loadModel(urdf);
  mot::sim::Options o;
  o.contact_links = {"block"};
  mot::sim::Simulator sim(urdf, {}, o, *m);
  EXPECT_EQ(sim.skippedMeshes(), 0);
  EXPECT_NE(sim.mjcf().find("type=\"mesh\""), std::string::npos);
  VectorXd q(m->nq());
  m->neutral(q);
  q[2] = 0.7;
  sim.reset(q);
  EXPECT_NEAR(sim.groundHeight(), 0.7, 1e-6);  // the box's bottom face: the block's origin
  double fz = 0;
  for (int k = 0; k < 1000; ++k) {
    sim.step();
    if (k >= 500) fz += sim.contactWrench(0)[2] / 500;
  }
  EXPECT_NEAR(sim.q()[2], 0.7, 2e-3);  // resting (MuJoCo's soft contact: a millimetre)
  EXPECT_NEAR(fz, 9.81, 0.05);
  EXPECT_LT(sim.v().norm(), 1e-3);
}

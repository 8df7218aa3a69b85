// Bad input gives a clear exception naming the culprit, and leaves the model usable.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "common/test_utils.h"
#include "model/model_fixture.h"

namespace {

using mot::model::mujoco::MujocoModel;
using mot::testing::messageOf;
using mot::testing::modelPath;
const auto writeTemp = mot::testing::writeTempFile;

class ErrorsTest : public mot::testing::ModelTest {};

TEST_F(ErrorsTest, MissingFile) {
  EXPECT_THROW(MujocoModel::fromUrdf("/nonexistent/robot.urdf"), std::invalid_argument);
  EXPECT_NE(messageOf([] { MujocoModel::fromUrdf("/nonexistent/robot.urdf"); }).find("/nonexistent/robot.urdf"), std::string::npos);
  EXPECT_NE(messageOf([] { MujocoModel::fromMjcf("/nonexistent/robot.xml"); }).find("does not exist"), std::string::npos);
  mot::model::LoadOptions options;
  options.srdf_path = "/nonexistent/robot.srdf";
  EXPECT_NE(messageOf([&] { MujocoModel::fromUrdf(modelPath("coman/coman.urdf"), options); }).find("/nonexistent/robot.srdf"),
            std::string::npos);
}

TEST_F(ErrorsTest, MalformedXml) {
  const std::string path = writeTemp("malformed.urdf", "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  const std::string message = messageOf([&] { MujocoModel::fromUrdf(path); });
  EXPECT_NE(message.find("malformed XML"), std::string::npos) << message;
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("line"), std::string::npos) << message;
  // Well-formed XML that is not a valid URDF (a joint to a missing link).
  const std::string bad = writeTemp("bad.urdf",
                                    "<robot name=\"r\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/>"
                                    "<child link=\"missing\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>");
  EXPECT_THROW(MujocoModel::fromUrdf(bad), std::invalid_argument);
  // Malformed MJCF: MuJoCo's message is passed on.
  const std::string mjcf_message = messageOf([] { MujocoModel::fromMjcfString("<mujoco><worldbody><body></mujoco>"); });
  EXPECT_NE(mjcf_message.find("cannot load model"), std::string::npos) << mjcf_message;
  // Malformed SRDF names its file and line.
  const std::string srdf = writeTemp("bad.srdf", "<robot name=\"coman\">\n<group name=\"g\">\n</robot>");
  mot::model::LoadOptions options;
  options.srdf_path = srdf;
  const std::string srdf_message = messageOf([&] { MujocoModel::fromUrdf(modelPath("coman/coman.urdf"), options); });
  EXPECT_NE(srdf_message.find(srdf), std::string::npos) << srdf_message;
}

TEST_F(ErrorsTest, UnknownLinkSuggestsClosestNames) {
  auto model = MujocoModel::fromUrdf(modelPath("coman/coman.urdf"));
  const std::string message = messageOf([&] { model->linkId("l_sol"); });
  EXPECT_NE(message.find("unknown link 'l_sol'"), std::string::npos) << message;
  EXPECT_NE(message.find("'l_sole'"), std::string::npos) << message;
  EXPECT_NE(messageOf([&] { model->jointIndexQ("LKneeSagg"); }).find("'LKneeSag'"), std::string::npos);
  // An SRDF chain naming an unknown link is skipped, as srdfdom does, with a warning naming the group, the
  // file's line and the closest names; the rest of the file is kept.
  const std::string srdf = writeTemp("typo.srdf",
                                     "<robot name=\"coman\">\n<group name=\"leg\"><chain base_link=\"Waist\" tip_link=\"l_sol\"/></group>\n"
                                     "<group name=\"arm\"><chain base_link=\"Waist\" tip_link=\"l_wrist\"/></group></robot>");
  mot::model::LoadOptions options;
  options.srdf_path = srdf;
  auto typo = MujocoModel::fromUrdf(modelPath("coman/coman.urdf"), options);
  ASSERT_EQ(typo->loadWarnings().size(), 1u);
  const std::string& warning = typo->loadWarnings()[0];
  EXPECT_NE(warning.find("group 'leg'"), std::string::npos) << warning;
  EXPECT_NE(warning.find(srdf + "':2"), std::string::npos) << warning;
  EXPECT_NE(warning.find("'l_sole'"), std::string::npos) << warning;
  EXPECT_TRUE(typo->srdf().findGroup("leg")->chains.empty());
  EXPECT_EQ(typo->srdf().findGroup("arm")->chains.size(), 1u);
}

TEST_F(ErrorsTest, WrongVectorSize) {
  auto model = MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"));
  const std::string message = messageOf([&] { model->setJointPosition(Eigen::VectorXd::Zero(35)); });
  EXPECT_NE(message.find("expected size 36"), std::string::npos) << message;
  EXPECT_THROW(model->setJointVelocity(Eigen::VectorXd::Zero(36)), std::invalid_argument);
  Eigen::MatrixXd wrong(6, 34);
  EXPECT_THROW(model->getJacobian(model->linkId("l_sole"), wrong), std::invalid_argument);
  Eigen::VectorXd q1(36);
  EXPECT_THROW(model->integrate(Eigen::VectorXd::Zero(36), Eigen::VectorXd::Zero(34), 0.1, q1), std::invalid_argument);
}

TEST_F(ErrorsTest, NanOrInfInStateDoesNotPoisonLaterCalls) {
  auto model = MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"));
  std::mt19937 rng(5);
  const Eigen::VectorXd q = mot::testing::randomConfiguration(*model, rng);
  model->setJointPosition(q);
  model->update();
  const Eigen::Isometry3d before = model->getPose("l_sole");

  Eigen::VectorXd bad = q;
  bad[10] = std::numeric_limits<double>::quiet_NaN();
  const std::string message = messageOf([&] { model->setJointPosition(bad); });
  // The coordinate by its name too (q10 of a floating base: the fourth joint after base_x..base_qz).
  EXPECT_NE(message.find("element 10 ('" + model->qNames()[10] + "') is NaN"), std::string::npos) << message;
  bad[10] = std::numeric_limits<double>::infinity();
  EXPECT_NE(messageOf([&] { model->setJointPosition(bad); }).find("infinite"), std::string::npos);
  Eigen::VectorXd bad_v = Eigen::VectorXd::Zero(model->nv());
  bad_v[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(model->setJointVelocity(bad_v), std::invalid_argument);
  Eigen::VectorXd zero_quaternion = q;
  zero_quaternion.segment<4>(3).setZero();
  EXPECT_NE(messageOf([&] { model->setJointPosition(zero_quaternion); }).find("quaternion"), std::string::npos);

  // The state is the last good one: queries still work and give what they gave.
  EXPECT_EQ(model->getJointPosition(), q);
  EXPECT_NO_THROW(model->update());
  EXPECT_TRUE(model->getPose("l_sole").isApprox(before, 1e-15));
}

TEST_F(ErrorsTest, QueryBeforeUpdateIsRefused) {
  auto model = MujocoModel::fromUrdf(modelPath("panda/panda.urdf"));
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  q[0] = 0.3;
  model->setJointPosition(q);
  const std::string message = messageOf([&] { model->getPose("panda_hand"); });
  EXPECT_NE(message.find("update()"), std::string::npos) << message;
  model->update();
  EXPECT_NO_THROW(model->getPose("panda_hand"));
}

}  // namespace

namespace {

// A '%' in a numeric attribute is reported by MoT, naming the line: urdfdom would have passed the text to
// printf as a format (a regression caught by ASan: `%s%n` in an origin reached console_bridge's printf).
TEST_F(ErrorsTest, NonNumericAttributesAreNamedBeforeUrdfdomSeesThem) {
  for (const char* value : {"0 0 %s%s%n", "0.1 abc 0", "1 2"}) {
    const std::string path = writeTemp("percent.urdf", std::string("<robot name=\"r\">\n<link name=\"a\">\n  <inertial><mass value=\"1\"/>"
                                                                   "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>\n</link>\n"
                                                                   "<link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" "
                                                                   "iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n"
                                                                   "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>\n"
                                                                   "  <origin xyz=\"") + value + "\"/>\n  <limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n");
    const std::string message = messageOf([&] { MujocoModel::fromUrdf(path); });
    if (std::string(value) == "1 2") {
      // A wrong count is urdfdom's to judge (it refuses it without echoing the text as a format).
      EXPECT_NE(message, "(no exception)");
      continue;
    }
    EXPECT_NE(message.find("line 7: attribute 'xyz' of <origin> is not a number"), std::string::npos) << message;
    EXPECT_NE(message.find(path), std::string::npos) << message;
  }
}

}  // namespace

namespace {
std::string graphUrdf(const std::vector<std::pair<std::string, std::string>>& joints) {
  std::set<std::string> links;
  for (const auto& [p, c] : joints) links.insert({p, c});
  std::string out = "<robot name=\"r\">\n";
  for (const auto& l : links)
    out += "<link name=\"" + l + "\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n";
  for (std::size_t i = 0; i < joints.size(); ++i)
    out += "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"" + joints[i].first + "\"/><child link=\"" +
           joints[i].second + "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  return out + "</robot>\n";
}
}  // namespace

// The joint graph is checked before urdfdom builds its tree: a loop back to an ancestor exhausted memory
// (std::bad_alloc after 3.5 GB), a link that is its own parent too, and a detached cycle was dropped.
TEST_F(ErrorsTest, TheJointGraphIsOneTree) {
  struct Case {
    std::vector<std::pair<std::string, std::string>> joints;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {{{"w", "a"}, {"a", "b"}, {"b", "a"}}, {"line 7", "joint 'j2'", "link 'a' already has a parent", "'j0' (line 5)"}},
      {{{"w", "a"}, {"a", "a"}}, {"line 5", "joint 'j1'", "'a' as both its parent and its child"}},
      {{{"w", "a"}, {"c", "d"}, {"d", "c"}}, {"cycle (c → d → c", "not connected to the root 'w'"}},
      {{{"w", "a"}, {"x", "b"}}, {"'w'", "'x'", "both roots"}},
  };
  for (const auto& c : cases) {
    const std::string path = writeTemp("graph.urdf", graphUrdf(c.joints));
    const std::string message = messageOf([&] { MujocoModel::fromUrdf(path); });
    EXPECT_NE(message.find(path), std::string::npos) << message;
    for (const auto& e : c.expected) EXPECT_NE(message.find(e), std::string::npos) << "'" << e << "' in: " << message;
  }
}

namespace {
std::string chainUrdf(int links) {
  std::string out = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= links; ++i) {
    const std::string k = std::to_string(i), parent = std::to_string(i - 1);
    out += "<link name=\"l" + k + "\"><inertial><mass value=\"0.1\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" "
           "iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>\n<joint name=\"j" + k + "\" type=\"revolute\">"
           "<parent link=\"l" + parent + "\"/><child link=\"l" + k + "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/>"
           "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n";
  }
  return out + "</robot>\n";
}
}  // namespace

// MuJoCo's XML reader refused a chain about 500 bodies deep ("XML parse error 18: nesting too deep"): the
// generated MJCF continues in included files. MuJoCo's compiler has its own depth limit (1023 bodies in
// series); past it the message names the link, its line and its place in the chain.
TEST_F(ErrorsTest, DeepChainsLoadUpToMujocosOwnLimit) {
  const int n = 1000;
  auto model = MujocoModel::fromUrdf(writeTemp("chain.urdf", chainUrdf(n)));
  ASSERT_EQ(model->nv(), n);
  EXPECT_NE(model->generatedMjcf().find("<!-- mot file: "), std::string::npos);
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = 0.002 * std::sin(0.1 * i);
  model->setJointPosition(q);
  model->update();
  // The same chain's forward kinematics, independently: T(l_k) = Π_i Trans(0, 0, 0.01) · Rot_y(q_i).
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int k = 1; k <= n; ++k) {
    T = T * Eigen::Translation3d(0, 0, 0.01) * Eigen::AngleAxisd(q[k - 1], Eigen::Vector3d::UnitY());
    if (k == 199 || k == 200 || k == 201 || k == 450 || k == n) {
      const Eigen::Isometry3d got = model->getPose("l" + std::to_string(k));
      EXPECT_LT((got.translation() - T.translation()).norm(), 1e-9) << "l" << k;
      EXPECT_LT((got.linear() - T.linear()).norm(), 1e-9) << "l" << k;
    }
  }
  const std::string path = writeTemp("too_deep.urdf", chainUrdf(1100));
  const std::string message = messageOf([&] { MujocoModel::fromUrdf(path); });
  for (const std::string& e : {path, std::string("line 2047: link 'l1023'"), std::string("body 1024 of a chain")})
    EXPECT_NE(message.find(e), std::string::npos) << "'" << e << "' in: " << message;
}

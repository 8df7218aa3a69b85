// Loading: masses as written, every link a frame, sole poses against the URDF chain composed here,
// floating base from the file or from the load option, SRDF groups, limits, inline MJCF.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <tinyxml2.h>

#include <map>
#include <sstream>

#include "common/finite_difference.h"
#include "common/test_utils.h"
#include "model/model_fixture.h"

namespace {

using mot::model::LoadOptions;
using mot::model::mujoco::MujocoModel;
using mot::testing::modelPath;

class LoadingTest : public mot::testing::ModelTest {};

// The pose of `link` at zero joint positions, composing the URDF joint origins by hand.
Eigen::Isometry3d urdfChainPose(const std::string& file, const std::string& link) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, Eigen::Isometry3d> parent_T_child;
  std::map<std::string, std::string> parent_of;
  for (auto* j = doc.FirstChildElement("robot")->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string child = j->FirstChildElement("child")->Attribute("link");
    parent_of[child] = j->FirstChildElement("parent")->Attribute("link");
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
    if (auto* o = j->FirstChildElement("origin")) {
      if (const char* s = o->Attribute("xyz")) std::istringstream(s) >> xyz.x() >> xyz.y() >> xyz.z();
      if (const char* s = o->Attribute("rpy")) std::istringstream(s) >> rpy.x() >> rpy.y() >> rpy.z();
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = xyz;
    T.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    parent_T_child[child] = T;
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::string l = link; parent_of.count(l); l = parent_of[l]) T = parent_T_child[l] * T;
  return T;
}

TEST_F(LoadingTest, TotalMassAsWritten) {
  EXPECT_NEAR(MujocoModel::fromUrdf(modelPath("coman/coman.urdf"))->getMass(), 31.4639, 1e-4);
  EXPECT_NEAR(MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"))->getMass(), 31.4639, 1e-4);
  EXPECT_NEAR(MujocoModel::fromUrdf(modelPath("bigman/bigman.urdf"))->getMass(), 141.972, 1e-3);
  EXPECT_NEAR(MujocoModel::fromUrdf(modelPath("panda/panda.urdf"))->getMass(), 17.4519, 1e-4);
  EXPECT_NEAR(MujocoModel::fromUrdf(modelPath("ur5/ur5.urdf"))->getMass(), 20.9939, 1e-4);
  EXPECT_NEAR(MujocoModel::fromUrdf(modelPath("iiwa14/iiwa14.urdf"))->getMass(), 30.61, 1e-4);
}

TEST_F(LoadingTest, FixedJointLinksAreFrames) {
  auto model = MujocoModel::fromUrdf(modelPath("coman/coman.urdf"));
  for (const char* link : {"l_sole", "r_sole", "l_wrist", "r_wrist", "Waist", "DWYTorso", "LSoftHand", "RSoftHand", "base_link"})
    EXPECT_NO_THROW(model->linkId(link)) << link;
  EXPECT_EQ(model->nv(), 29);
  EXPECT_EQ(model->nu(), 29);
  EXPECT_FALSE(model->isFloatingBase());
}

TEST_F(LoadingTest, SolePosesMatchTheUrdfChain) {
  for (const std::string file : {"coman/coman.urdf", "coman/coman_floating_base.urdf", "bigman/bigman.urdf"}) {
    auto model = MujocoModel::fromUrdf(modelPath(file));
    for (const std::string link : {"l_sole", "r_sole", "l_wrist", "r_wrist"}) {
      const Eigen::Isometry3d expected = urdfChainPose(modelPath(file), link);
      const Eigen::Isometry3d actual = model->getPose(link);
      EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-12) << file << " " << link;
      EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-12) << file << " " << link;
    }
  }
  // COMAN's feet: 0.5168 m below the floating-base origin's height, symmetric in y.
  auto coman = MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"));
  const Eigen::Vector3d l = coman->getPose("l_sole").translation(), r = coman->getPose("r_sole").translation();
  EXPECT_NEAR(l.y(), -r.y(), 1e-12);
  EXPECT_NEAR(l.z(), r.z(), 1e-12);
}

TEST_F(LoadingTest, FloatingBaseFromFileAndFromOption) {
  auto from_file = MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"));
  EXPECT_TRUE(from_file->isFloatingBase());
  EXPECT_EQ(from_file->nq(), 36);
  EXPECT_EQ(from_file->nv(), 35);
  EXPECT_EQ(from_file->nu(), 29);
  EXPECT_EQ(from_file->jointNames()[0], "reference");
  Eigen::VectorXd q0(36);
  from_file->neutral(q0);
  EXPECT_NEAR(q0[2], 0.5168, 1e-12);
  EXPECT_EQ(q0.segment<4>(3), Eigen::Vector4d(1, 0, 0, 0));

  LoadOptions options;
  options.floating_base = true;
  auto from_option = MujocoModel::fromUrdf(modelPath("coman/coman.urdf"), options);
  EXPECT_TRUE(from_option->isFloatingBase());
  EXPECT_EQ(from_option->nv(), 35);
  auto walkman = MujocoModel::fromUrdf(modelPath("bigman/bigman.urdf"), options);  // root "world" -> fixed -> base_link
  EXPECT_TRUE(walkman->isFloatingBase());
  EXPECT_EQ(walkman->nv(), 31 + 6);
  // The floating base moves the whole robot: J of a sole has full rank 6 on the base columns.
  Eigen::MatrixXd J(6, from_option->nv());
  from_option->getJacobian(from_option->linkId("l_sole"), J);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(J.leftCols<6>()).rank(), 6);
}

TEST_F(LoadingTest, LimitsFromUrdf) {
  auto model = MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"));
  const int knee_q = model->jointIndexQ("LKneeSag"), knee_v = model->jointIndexV("LKneeSag");
  // <limit effort="50" lower="-0.1745" upper="1.9199" velocity="4.0"/> (COMAN's knee), and the base unbounded.
  EXPECT_EQ(model->qMin()[knee_q], -0.1745);
  EXPECT_EQ(model->qMax()[knee_q], 1.9199);
  EXPECT_EQ(model->vMax()[knee_v], 4.0);
  EXPECT_EQ(model->effortMax()[knee_v], 50.0);
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(std::isinf(model->qMax()[i]));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(model->effortMax()[i], 0.0);
  // UR5: velocity 3.15 rad/s on the shoulder, effort 150 N m.
  auto ur5 = MujocoModel::fromUrdf(modelPath("ur5/ur5.urdf"));
  EXPECT_NEAR(ur5->vMax()[ur5->jointIndexV("shoulder_pan_joint")], 3.15, 1e-12);
  EXPECT_NEAR(ur5->effortMax()[ur5->jointIndexV("shoulder_pan_joint")], 150, 1e-12);
}

TEST_F(LoadingTest, SrdfGroupsAndChains) {
  LoadOptions options;
  options.srdf_path = modelPath("coman/coman.srdf");
  auto model = MujocoModel::fromUrdf(modelPath("coman/coman.urdf"), options);
  const auto* leg = model->srdf().findGroup("left_leg");
  ASSERT_NE(leg, nullptr);
  ASSERT_EQ(leg->chains.size(), 1u);
  EXPECT_EQ(leg->chains[0].base_link, "Waist");
  EXPECT_EQ(leg->chains[0].tip_link, "l_sole");
  for (const char* g : {"right_leg", "left_arm", "right_arm", "torso"}) EXPECT_NE(model->srdf().findGroup(g), nullptr) << g;
  EXPECT_FALSE(model->srdf().disabled_collisions.empty());
  const auto* chains = model->srdf().findGroup("chains");
  ASSERT_NE(chains, nullptr);
  EXPECT_EQ(chains->subgroups.size(), 5u);
  options.srdf_path = modelPath("coman/coman_floating_base.srdf");
  auto floating = MujocoModel::fromUrdf(modelPath("coman/coman_floating_base.urdf"), options);
  const auto* arms = floating->srdf().findGroup("arms");
  ASSERT_NE(arms, nullptr);
  EXPECT_EQ(arms->subgroups, (std::vector<std::string>{"left_arm", "right_arm"}));
}

TEST_F(LoadingTest, JointOrderFollowsTheFile) {
  auto model = MujocoModel::fromUrdf(modelPath("panda/panda.urdf"));
  ASSERT_EQ(model->nv(), 9);  // 7 arm joints + 2 fingers (the mimic finger is an independent dof)
  for (int i = 0; i < 7; ++i) EXPECT_EQ(model->jointNames()[i], "panda_joint" + std::to_string(i + 1));
}

const char* kInlineMjcf = R"(
<mujoco model="three_link">
  <compiler angle="radian"/>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.02 0.03 0.04"/>
      <body name="upper" pos="0.1 0 0" euler="0.3 0 0">
        <joint name="shoulder" type="hinge" axis="0 1 0" range="-2 2" limited="true"/>
        <inertial pos="0.1 0 0" mass="1" diaginertia="0.01 0.01 0.005"/>
        <body name="lower" pos="0.2 0 0">
          <joint name="slider" type="slide" axis="1 0 0"/>
          <inertial pos="0.05 0.01 0" mass="0.5" diaginertia="0.002 0.003 0.001"/>
          <body name="tip" pos="0.1 0 0.02"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

TEST_F(LoadingTest, InlineMjcfJacobiansMatchFiniteDifferences) {
  auto model = MujocoModel::fromMjcfString(kInlineMjcf);
  EXPECT_TRUE(model->isFloatingBase());
  EXPECT_EQ(model->nq(), 9);
  EXPECT_EQ(model->nv(), 8);
  EXPECT_NEAR(model->getMass(), 3.5, 1e-12);
  EXPECT_NEAR(model->qMax()[model->jointIndexQ("shoulder")], 2.0, 1e-12);
  std::mt19937 rng(3);
  Eigen::MatrixXd J(6, 8), Jc(3, 8);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = mot::testing::randomConfiguration(*model, rng);
    model->setJointPosition(q);
    model->update();
    for (const char* name : {"tip", "lower", "base"}) {
      const int link = model->linkId(name);
      model->getJacobian(link, J);
      const Eigen::MatrixXd fd = mot::testing::finiteDifferencePose(*model, q, [&](const mot::model::ModelInterface& m) {
        Eigen::Isometry3d T;
        m.getPose(link, T);
        return T;
      });
      EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-6) << name;
    }
    model->getCOMJacobian(Jc);
    const Eigen::MatrixXd fd_com = mot::testing::finiteDifference(*model, q, [](const mot::model::ModelInterface& m) {
      Eigen::Vector3d c;
      m.getCOM(c);
      return Eigen::VectorXd(c);
    });
    EXPECT_LT((Jc - fd_com).cwiseAbs().maxCoeff(), 1e-6);
  }
}

}  // namespace

// Models as robots ship them: fixed-joint links merged into the moving link they ride on (zero-inertia
// sensor frames cost nothing), an invalid inertia bounded with a warning that names the URDF link and line,
// SRDF entries skipped as srdfdom skips them, MJCF scenes with world objects beside the robot, sites as
// frames, mesh paths relative to the model file; and what stays an error, named.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>

#include "common/test_utils.h"
#include "model/model_fixture.h"

namespace {

using mot::model::mujoco::MujocoModel;
using mot::testing::messageOf;
using mot::testing::modelPath;
const auto writeTemp = mot::testing::writeTempFile;

class ShippedModelsTest : public mot::testing::ModelTest {};

// An arm link with a massless, inertia-less camera frame on a fixed joint, and a moving finger without mass.
const char* kArm = R"(<robot name="arm">
  <link name="base"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0 0 0.2"/><mass value="2"/><inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="camera"><inertial><origin xyz="0.1 0 0"/><mass value="0.5"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="finger"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="camera_mount" type="fixed"><parent link="upper"/><child link="camera"/><origin xyz="0 0 0.4" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="grip" type="prismatic"><parent link="upper"/><child link="finger"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="0.1"/></joint>
</robot>
)";

TEST_F(ShippedModelsTest, FixedLinksMergeIntoTheirMovingParentAndInvalidInertiasAreBoundedByName) {
  const std::string path = writeTemp("arm.urdf", kArm);
  auto model = MujocoModel::fromUrdf(path);
  // The camera's 0.5 kg ride on 'upper', the camera still a frame; the mass is the dynamics', the massless
  // finger's floor (1e-9 kg, urdf_inertia.h) included.
  EXPECT_NEAR(model->getMass(), 3.5 + 1e-9, 1e-15);
  model->linkId("camera");
  // Merged: m = 2.5, c = (2·(0,0,0.2) + 0.5·(0,0,0.4)+0.5·R(0.1,0,0)) / 2.5; the rotation puts the camera's
  // offset on the upper link's y axis.
  const mjModel* m = model->mujocoModel();
  const int upper = model->linkId("upper");
  EXPECT_NEAR(m->body_mass[upper], 2.5, 1e-14);
  EXPECT_NEAR(m->body_ipos[3 * upper + 1], 0.5 * 0.1 / 2.5, 1e-12);
  EXPECT_NEAR(m->body_ipos[3 * upper + 2], (2 * 0.2 + 0.5 * 0.4) / 2.5, 1e-12);
  EXPECT_EQ(m->body_mass[model->linkId("camera")], 0.0);
  // The massless moving finger: bounded, with one warning naming the link and its line (5), never refused.
  ASSERT_EQ(model->loadWarnings().size(), 1u);
  const std::string& w = model->loadWarnings()[0];
  EXPECT_NE(w.find("link 'finger'"), std::string::npos) << w;
  EXPECT_NE(w.find("line 5"), std::string::npos) << w;
  EXPECT_NE(w.find(path), std::string::npos) << w;
  EXPECT_LT(m->body_mass[model->linkId("finger")], 1e-8);
}

TEST_F(ShippedModelsTest, NegativeOrNanMassIsRefusedByLinkAndLine) {
  std::string text = kArm;
  text.replace(text.find("<mass value=\"2\"/>"), 17, "<mass value=\"-5\"/>");
  const std::string message = messageOf([&] { MujocoModel::fromUrdf(writeTemp("negative.urdf", text)); });
  EXPECT_NE(message.find("link 'upper'"), std::string::npos) << message;
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
  text = kArm;
  text.replace(text.find("<mass value=\"2\"/>"), 17, "<mass value=\"nan\"/>");
  EXPECT_NE(messageOf([&] { MujocoModel::fromUrdf(writeTemp("nan.urdf", text)); }).find("link 'upper'"), std::string::npos);
}

TEST_F(ShippedModelsTest, PublicUrdfsLoadAsShipped) {
  // Zero-inertia sensor frames, dummy links, point masses (iCub), mimic grippers (Talos): all load.
  const std::string erd = modelPath("example-robot-data/robots/");
  mot::model::LoadOptions floating;
  floating.floating_base = true;
  auto icub = MujocoModel::fromUrdf(erd + "icub_description/robots/icub.urdf", floating);
  EXPECT_GT(icub->loadWarnings().size(), 0u);  // its point masses, bounded and named
  for (const auto& w : icub->loadWarnings()) EXPECT_NE(w.find("URDF '"), std::string::npos) << w;
  floating.srdf_path = erd + "talos_data/srdf/talos.srdf";
  auto talos = MujocoModel::fromUrdf(erd + "talos_data/robots/talos_reduced.urdf", floating);
  EXPECT_EQ(talos->nu(), 32);
  floating.srdf_path = erd + "go1_description/srdf/go1.srdf";
  auto go1 = MujocoModel::fromUrdf(erd + "go1_description/urdf/go1.urdf", floating);
  EXPECT_EQ(go1->nu(), 12);
  EXPECT_NEAR(go1->getMass(), 13.1005, 1e-3);
}

TEST_F(ShippedModelsTest, SrdfEntriesTheFileCannotSupportAreSkippedAndNamed) {
  const std::string srdf = writeTemp("lenient.srdf", R"(<robot name="arm">
<group name="arm"><chain base_link="base" tip_link="camera"/><link name="gripper"/></group>
<group_state name="home"><joint name="shoulder" value="0"/></group_state>
<group_state name="ready" group="arm"><joint name="shoulder" value="0.5"/></group_state>
<disable_collisions link1="base" link2="nowhere" reason="Never"/>
</robot>
)");
  mot::model::LoadOptions options;
  options.srdf_path = srdf;
  auto model = MujocoModel::fromUrdf(writeTemp("arm2.urdf", kArm), options);
  const auto& s = model->srdf();
  ASSERT_EQ(s.group_states.size(), 1u);
  EXPECT_EQ(s.group_states[0].name, "ready");
  EXPECT_EQ(s.findGroup("arm")->chains.size(), 1u);
  EXPECT_TRUE(s.findGroup("arm")->links.empty());
  EXPECT_TRUE(s.disabled_collisions.empty());
  std::string all;
  for (const auto& w : model->loadWarnings()) all += w + "\n";
  EXPECT_NE(all.find(":3: <group_state> lacks attribute 'group'"), std::string::npos) << all;
  EXPECT_NE(all.find("link 'gripper'"), std::string::npos) << all;
  EXPECT_NE(all.find("link 'nowhere'"), std::string::npos) << all;
}

TEST_F(ShippedModelsTest, MjcfScenesLoadFromAnyDirectoryWithWorldObjectsLeftOut) {
  // Menagerie's G1 scene: meshes under assets/ relative to the file, mocap targets beside the robot.
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(::testing::TempDir());
  auto g1 = MujocoModel::fromMjcf(modelPath("menagerie/unitree_g1/scene.xml"));
  std::filesystem::current_path(cwd);
  EXPECT_TRUE(g1->isFloatingBase());
  EXPECT_EQ(g1->nu(), 37);
  auto bare = MujocoModel::fromMjcf(modelPath("menagerie/unitree_g1/g1.xml"));
  EXPECT_NEAR(g1->getMass(), bare->getMass(), 1e-12);  // the mocap targets are world objects
  // Sites are frames, with their body's Jacobian at the site.
  const int foot = g1->linkId("left_foot");
  Eigen::MatrixXd J(6, g1->nv());
  g1->getJacobian(foot, J);
  EXPECT_GT(J.norm(), 0.1);
  EXPECT_THROW(g1->linkId("left_fot"), std::invalid_argument);

  // A loose free box beside a robot is a world object; the robot's base is the first free body.
  const std::string scene = writeTemp("loose.xml", R"(<mujoco><worldbody>
  <body name="robot"><freejoint name="root"/><geom type="box" size="0.1 0.1 0.1" mass="2"/>
    <body name="arm" pos="0.2 0 0"><joint name="j1" type="hinge"/><geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/></body></body>
  <body name="crate" pos="1 0 0"><freejoint/><geom type="box" size="0.2 0.2 0.2" mass="5"/></body>
</worldbody></mujoco>)");
  auto robot = MujocoModel::fromMjcf(scene);
  EXPECT_EQ(robot->nq(), 8);
  EXPECT_NEAR(robot->getMass(), 3.0, 1e-12);
  mot::model::LoadOptions options;
  options.base = "crate";
  auto crate = MujocoModel::fromMjcf(scene, options);
  EXPECT_EQ(crate->nq(), 7);
  options.base = "crat";
  const std::string message = messageOf([&] { MujocoModel::fromMjcf(scene, options); });
  EXPECT_NE(message.find("'crate'"), std::string::npos) << message;
}

TEST_F(ShippedModelsTest, BrokenFilesAreNamed) {
  // A missing mesh names the file MuJoCo could not open.
  const std::string xml = writeTemp("nomesh.xml", R"(<mujoco><asset><mesh name="m" file="absent.stl"/></asset>
<worldbody><body><joint type="hinge"/><geom type="mesh" mesh="m"/></body></worldbody></mujoco>)");
  const std::string message = messageOf([&] { MujocoModel::fromMjcf(xml); });
  EXPECT_NE(message.find(xml), std::string::npos) << message;
  EXPECT_NE(message.find("absent.stl"), std::string::npos) << message;
}

}  // namespace

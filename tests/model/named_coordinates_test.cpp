// Coordinates by name (model_interface.h: qNames, vNames, qOf, vOf, qAt, vAt): a floating base's six velocity
// coordinates have their own names, and vectors can be written and read without knowing MoT's tree order.
#include <gtest/gtest.h>

#include "common/test_utils.h"
#include "mot/model/model_interface.h"

namespace {

TEST(NamedCoordinates, AFloatingBaseNamesItsAxes) {
  auto coman = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  const std::vector<std::string> v6 = {"base_x", "base_y", "base_z", "base_wx", "base_wy", "base_wz"};
  const std::vector<std::string> q7 = {"base_x", "base_y", "base_z", "base_qw", "base_qx", "base_qy", "base_qz"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(coman->jointNameOfV(i), v6[static_cast<std::size_t>(i)]);
  EXPECT_EQ(std::vector<std::string>(coman->qNames().begin(), coman->qNames().begin() + 7), q7);
  ASSERT_EQ(coman->qNames().size(), static_cast<std::size_t>(coman->nq()));
  ASSERT_EQ(coman->vNames().size(), static_cast<std::size_t>(coman->nv()));
  // Every joint's coordinate carries the joint's name, at the joint's index.
  for (std::size_t j = 1; j < coman->jointNames().size(); ++j) {
    const auto& joint = coman->jointNames()[j];
    EXPECT_EQ(coman->qNames()[static_cast<std::size_t>(coman->jointIndexQ(joint))], joint);
    EXPECT_EQ(coman->jointNameOfV(coman->jointIndexV(joint)), joint);
  }
  auto panda = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  EXPECT_EQ(panda->qNames(), panda->vNames());
  EXPECT_EQ(panda->qNames(), panda->jointNames());  // fixed base, 1-DoF joints: the joint names themselves
}

TEST(NamedCoordinates, QOfAndVOfWriteByNameAndQAtReads) {
  auto coman = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd neutral(coman->nq());
  coman->neutral(neutral);
  const Eigen::VectorXd q = mot::model::qOf(*coman, {{"LKneeSag", 1.0}, {"base_z", 0.5}});
  for (int i = 0; i < coman->nq(); ++i) {
    const auto& name = coman->qNames()[static_cast<std::size_t>(i)];
    EXPECT_EQ(q[i], name == "LKneeSag" ? 1.0 : name == "base_z" ? 0.5 : neutral[i]) << name;
  }
  EXPECT_EQ(mot::model::qAt(*coman, q, "LKneeSag"), 1.0);
  const Eigen::VectorXd q2 = mot::model::qOf(*coman, {{"RKneeSag", 0.25}}, q);
  EXPECT_EQ(mot::model::qAt(*coman, q2, "LKneeSag"), 1.0);
  EXPECT_EQ(mot::model::qAt(*coman, q2, "RKneeSag"), 0.25);
  const Eigen::VectorXd v = mot::model::vOf(*coman, {{"base_wz", 0.2}, {"LKneeSag", -1.0}});
  EXPECT_EQ(v[5], 0.2);
  EXPECT_EQ(v[coman->jointIndexV("LKneeSag")], -1.0);
  EXPECT_EQ((v.array() != 0.0).count(), 2);
  EXPECT_EQ(mot::model::vAt(*coman, v, "base_wz"), 0.2);
}

TEST(NamedCoordinates, BadNamesAndSizesAreNamed) {
  auto coman = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  try {
    (void)mot::model::qOf(*coman, {{"LKneeSagg", 1.0}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LKneeSag"), std::string::npos) << e.what();  // the closest name
  }
  EXPECT_THROW((void)mot::model::vOf(*coman, {{"base_qw", 1.0}}), std::invalid_argument);  // a q name, not a v one
  EXPECT_THROW((void)mot::model::qOf(*coman, {}, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW((void)mot::model::qAt(*coman, Eigen::VectorXd::Zero(3), "LKneeSag"), std::invalid_argument);
}

}  // namespace

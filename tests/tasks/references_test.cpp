// References that mean what they say: a pose-only reference is a still target (no feed-forward left over from an
// earlier call), and Postural's coordinates (all, or the joints alone on a floating base).
#include <gtest/gtest.h>

#include <fstream>

#include "common/test_utils.h"
#include "mot/io/problem_file.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/postural.h"

namespace {

using mot::tasks::velocity::Cartesian;
using mot::tasks::velocity::CoM;
using mot::tasks::velocity::Postural;

std::shared_ptr<mot::model::ModelInterface> coman() {
  auto m = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd q(m->nq());
  m->neutral(q);
  q = mot::model::qOf(*m, {{"LKneeSag", 0.6}, {"RKneeSag", 0.6}, {"LHipSag", -0.3}, {"RHipSag", -0.3}}, q);
  m->setJointPosition(q);
  m->update();
  return m;
}

TEST(References, APoseOnlyReferenceDropsTheFeedForward) {
  auto m = coman();
  Cartesian hand(m, "l_wrist", "Waist", "hand");
  mot::model::Vector6d twist;
  twist << 0.1, 0, 0, 0, 0, 0.2;
  hand.setReference(hand.reference(), twist);
  hand.update();
  EXPECT_NEAR(hand.b()[0], 0.1, 1e-12);  // at its own pose, b is the feed-forward
  hand.setReference(hand.reference());
  EXPECT_EQ(hand.referenceTwist().norm(), 0.0);
  hand.update();
  EXPECT_LT(hand.b().norm(), 1e-12);  // a reused task does not keep moving

  CoM com(m);
  com.setReference(com.reference(), Eigen::Vector3d(0, 0, -0.1));
  com.setReference(com.reference());
  EXPECT_EQ(com.referenceVelocity().norm(), 0.0);

  Postural posture(m);
  posture.setReference(m->getJointPosition(), Eigen::VectorXd::Ones(m->nv()));
  posture.setReference(m->getJointPosition());
  EXPECT_EQ(posture.referenceVelocity().norm(), 0.0);
}

TEST(References, PosturalJointsLeavesTheBaseFreeAndAllIsTheDefault) {
  auto m = coman();
  Postural all(m), joints(m, "joints", Postural::Coordinates::Joints);
  EXPECT_EQ(all.coordinates(), Postural::Coordinates::All);
  ASSERT_EQ(all.rows(), m->nv());
  ASSERT_EQ(joints.rows(), m->nv() - 6);
  Eigen::VectorXd q_ref = m->getJointPosition();
  q_ref[2] += 0.1;  // the base 10 cm up
  q_ref[m->jointIndexQ("LKneeSag")] += 0.2;
  all.setReference(q_ref);
  joints.setReference(q_ref);
  all.update();
  joints.update();
  EXPECT_LT((joints.A().leftCols(6)).norm(), 1e-15);
  EXPECT_LT((joints.A().rightCols(m->nv() - 6) - Eigen::MatrixXd::Identity(m->nv() - 6, m->nv() - 6)).norm(), 1e-15);
  EXPECT_NEAR(all.b()[2], all.lambda() * 0.1, 1e-12);
  const int k = m->jointIndexV("LKneeSag");
  EXPECT_NEAR(all.b()[k], all.lambda() * 0.2, 1e-12);
  EXPECT_NEAR(joints.b()[k - 6], joints.lambda() * 0.2, 1e-12);
  EXPECT_EQ(joints.error().size(), m->nv() - 6);
  // On a fixed base, both are the same task.
  auto panda = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  EXPECT_EQ(Postural(panda, "p", Postural::Coordinates::Joints).rows(), panda->nv());
}

TEST(References, PosturalCoordinatesFromYaml) {
  const std::string text = mot::testing::exampleText(
      "squat.yaml", {{"Posture: {type: Postural", "Posture: {type: Postural, coordinates: joints"}});
  const std::string path = ::testing::TempDir() + "postural_joints.yaml";
  std::ofstream(path) << text;
  auto p = mot::io::loadProblem(path);
  auto posture = std::dynamic_pointer_cast<Postural>(p.task("Posture"));
  ASSERT_TRUE(posture);
  EXPECT_EQ(posture->coordinates(), Postural::Coordinates::Joints);
  std::ofstream(path) << mot::testing::exampleText(
      "squat.yaml", {{"Posture: {type: Postural", "Posture: {type: Postural, coordinates: joint"}});
  try {
    (void)mot::io::loadProblem(path);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'joints'"), std::string::npos) << e.what();
  }
}

}  // namespace

// ModelInterface::clone: an independent copy with the same robot, limits, SRDF, sensors and state, made without
// loading the file again.
#include <gtest/gtest.h>

#include "common/test_utils.h"
#include "mot/model/model_interface.h"

namespace {

using mot::testing::modelPath;

TEST(ModelClone, SameRobotLimitsSrdfAndStateThenIndependent) {
  mot::model::LoadOptions options;
  options.srdf_path = modelPath("coman/coman_floating_base.srdf");
  const auto model = mot::model::loadModel(modelPath("coman/coman_floating_base.urdf"), options);
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("LKneeSag")] = 0.7;
  model->setJointPosition(q);
  model->setJointVelocity(Eigen::VectorXd::Constant(model->nv(), 0.1));
  model->update();

  const auto copy = model->clone();
  EXPECT_EQ(copy->linkNames(), model->linkNames());
  EXPECT_EQ(copy->qNames(), model->qNames());
  EXPECT_EQ(copy->isFloatingBase(), model->isFloatingBase());
  EXPECT_EQ(copy->qMin(), model->qMin());
  EXPECT_EQ(copy->qMax(), model->qMax());
  EXPECT_EQ(copy->vMax(), model->vMax());
  EXPECT_EQ(copy->effortMax(), model->effortMax());
  EXPECT_EQ(copy->srdf().groups.size(), model->srdf().groups.size());
  EXPECT_EQ(copy->forceTorqueSensors(), model->forceTorqueSensors());
  EXPECT_EQ(copy->getJointPosition(), model->getJointPosition());
  EXPECT_EQ(copy->getJointVelocity(), model->getJointVelocity());
  // Updated like the original: queries work at once and agree bitwise (same MuJoCo model, same state).
  const std::string hand = "LSoftHand";
  EXPECT_EQ(copy->getPose(hand).matrix(), model->getPose(hand).matrix());
  EXPECT_EQ(copy->getJacobian(hand), model->getJacobian(hand));

  // Independent: moving the copy leaves the original where it was.
  const Eigen::Isometry3d before = model->getPose(hand);
  q[model->jointIndexQ("LShSag")] = 1.0;
  copy->setJointPosition(q);
  copy->update();
  EXPECT_FALSE(copy->getPose(hand).isApprox(before));
  EXPECT_EQ(model->getPose(hand).matrix(), before.matrix());
}

}  // namespace

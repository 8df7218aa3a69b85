// The admittance tasks' update (the filter, the wrench moved to the task's point, the implicit step, the
// displaced reference) and the loop's measurements (setMeasuredWrench/Torque) do not touch the heap.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "common/test_utils.h"
#include "mot/tasks/velocity/cartesian_admittance.h"
#include "mot/tasks/velocity/joint_admittance.h"

namespace {

using mot::testing::AllocationCounter;
namespace vt = mot::tasks::velocity;

TEST(AdmittanceNoAlloc, UpdatesDoNotAllocate) {
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"),
                                     mot::testing::loadOptions(true, mot::testing::modelPath("coman/coman_floating_base.srdf")));
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  model->setJointPosition(q);
  model->update();
  vt::CartesianAdmittance hand(model, "l_wrist", "l_arm_ft", 1e-3, "DWYTorso", "hand");
  hand.setCompliance(mot::model::Vector6d::Constant(0.01));
  hand.setStiffness(mot::model::Vector6d::Constant(100));
  vt::CartesianAdmittance body(model, "l_wrist", "l_arm_ft", 1e-3, "world", "body");
  body.setBodyFrame(true);
  body.setCompliance(mot::model::Vector6d::Constant(0.01));
  vt::JointAdmittance arm(model, 1e-3);
  Eigen::VectorXd compliance = Eigen::VectorXd::Constant(model->nv(), 0.01);
  compliance.head(6).setZero();  // the floating base has none
  arm.setCompliance(compliance);
  const Eigen::VectorXd tau = Eigen::VectorXd::Constant(model->nv(), 0.5);
  mot::model::Vector6d w;
  w << 1, 2, 3, 0.1, 0.2, 0.3;
  // Built: one update first (the model's dynamics workspace, which JointAdmittance's h needs, is made on its
  // first use; without this the first counted cycle sees it in some link orders of the test binary).
  hand.update();
  body.update();
  arm.update();
  for (int cycle = 0; cycle < 5; ++cycle) {
    q[model->jointIndexQ("LElbj")] -= 0.05;
    model->setJointPosition(q);
    model->update();
    AllocationCounter counter;
    hand.setMeasuredWrench(w);
    body.setMeasuredWrench(w);
    arm.setMeasuredTorque(tau);
    hand.update();
    body.update();
    arm.update();
    EXPECT_EQ(counter.count(), 0u) << "cycle " << cycle;
  }
  EXPECT_GT(hand.displacement().norm(), 0.0);
  EXPECT_GT(arm.displacement().norm(), 0.0);
}

}  // namespace

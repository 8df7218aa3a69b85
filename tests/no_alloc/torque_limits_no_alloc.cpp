// TorqueLimits' update (M, h, the wrenches' Jᵀw, the rows), its torque() and load(), and the after-solve
// hook do not touch the heap.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "common/test_utils.h"
#include "mot/constraints/velocity/torque_limits.h"

TEST(TorqueLimitsNoAlloc, UpdateDoesNotAllocate) {
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd q(model->nq()), v = Eigen::VectorXd::Constant(model->nv(), 0.1), tau(model->nv());
  model->neutral(q);
  mot::constraints::velocity::TorqueLimits k(model, 1e-3, 0.5, {"l_sole", "r_sole"});
  mot::model::Vector6d w = mot::model::Vector6d::Zero();
  w[2] = 150.0;
  model->setJointPosition(q);
  model->update();
  k.update();  // built: the model's dynamics workspace is made on its first use
  for (int cycle = 0; cycle < 5; ++cycle) {
    q[model->jointIndexQ("LKneeSag")] += 0.05;
    model->setJointPosition(q);
    model->setJointVelocity(v);
    model->update();
    mot::testing::AllocationCounter counter;
    k.setExternalWrench(0, w);
    k.setExternalWrench(1, w);
    k.update();
    k.torque(v, tau);
    const double load = k.load(v);
    k.afterSolve(v);
    EXPECT_EQ(counter.count(), 0u) << "cycle " << cycle;
    EXPECT_GT(load, 0.0);
  }
}

// Once a model is loaded, a control cycle's state setting, update() and every query allocate nothing.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "common/test_utils.h"
#include "mot/model/mujoco/mujoco_model.h"

namespace {

TEST(ModelNoAlloc, UpdateAndQueries) {
  auto model = mot::model::mujoco::MujocoModel::fromUrdf(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  const int nv = model->nv();
  std::mt19937 rng(1);
  const Eigen::VectorXd q = mot::testing::randomConfiguration(*model, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(nv, -1, 1);
  Eigen::MatrixXd J(6, nv), Jc(3, nv), M(nv, nv), A(6, nv);
  Eigen::VectorXd h(nv), g(nv), q_out(model->nq()), v_out(nv);
  Eigen::Isometry3d T;
  Eigen::Vector3d c;
  mot::model::Vector6d twist;
  const int sole = model->linkId("l_sole"), waist = model->linkId("Waist"), wrist = model->linkId("r_wrist");

  auto cycle = [&] {
    model->setJointPosition(q);
    model->setJointVelocity(v);
    model->update();
    model->getPose(sole, T);
    model->getPose(wrist, waist, T);
    model->getJacobian(sole, J);
    model->getJacobian(sole, Eigen::Vector3d(0.01, 0.02, 0.03), J);
    model->getRelativeJacobian(wrist, waist, J);
    model->getTwist(sole, twist);
    model->getRelativeTwist(wrist, waist, twist);
    model->getJdotTimesV(sole, twist);
    model->getCOM(c);
    model->getCOMJacobian(Jc);
    model->getCOMVelocity(c);
    model->getCOMJdotTimesV(c);
    model->getInertiaMatrix(M);
    model->getNonlinearTerms(h);
    model->getGravity(g);
    model->getCentroidalMomentumMatrix(A);
    model->getCentroidalMomentum(twist);
    model->integrate(q, v, 0.001, q_out);
    model->difference(q_out, q, v_out);
  };
  cycle();  // warm-up
  mot::testing::AllocationCounter counter;
  for (int i = 0; i < 10; ++i) cycle();
  EXPECT_EQ(counter.count(), 0u);
}

TEST(ModelNoAlloc, CounterSeesAllocations) {
  // The counter itself works: an Eigen allocation and a std::vector are both seen.
  mot::testing::AllocationCounter counter;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(100);
  std::vector<int> y(10);
  EXPECT_GE(counter.count(), 2u);
  EXPECT_EQ(x.size() + static_cast<Eigen::Index>(y.size()), 110);
}

}  // namespace

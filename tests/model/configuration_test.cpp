// integrate / difference on the floating base: inverse of each other, quaternion normalised.
#include <gtest/gtest.h>

#include "common/test_utils.h"
#include "model/model_fixture.h"

namespace {

using mot::model::mujoco::MujocoModel;

class ConfigurationTest : public mot::testing::ModelTest {};

TEST_F(ConfigurationTest, IntegrateAndDifferenceAreInverse) {
  auto model = MujocoModel::fromUrdf(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd q1(model->nq()), q_back(model->nq()), v_back(model->nv());
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q0 = mot::testing::randomConfiguration(*model, rng);
    Eigen::VectorXd v(model->nv());
    for (int i = 0; i < model->nv(); ++i) v[i] = u(rng);
    const double dt = 0.5;
    model->integrate(q0, v, dt, q1);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    model->difference(q1, q0, v_back);
    EXPECT_LT((v_back - v * dt).cwiseAbs().maxCoeff(), 1e-10);
    model->integrate(q0, v_back, 1.0, q_back);
    // the same rotation (q and −q are one rotation), the same everything else
    const double sign = q_back.segment<4>(3).dot(q1.segment<4>(3)) < 0 ? -1 : 1;
    EXPECT_LT((q_back.head<3>() - q1.head<3>()).norm(), 1e-12);
    EXPECT_LT((sign * q_back.segment<4>(3) - q1.segment<4>(3)).norm(), 1e-12);
    EXPECT_LT((q_back.tail(model->nq() - 7) - q1.tail(model->nq() - 7)).norm(), 1e-12);
  }
}

TEST_F(ConfigurationTest, BaseVelocityConvention) {
  // v = [ṗ in world ; ω in the base frame]: a pure base angular velocity about the base's own x axis
  // rotates about that axis even when the base is turned.
  auto model = MujocoModel::fromUrdf(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd q(model->nq()), q1(model->nq()), v = Eigen::VectorXd::Zero(model->nv());
  model->neutral(q);
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  q.segment<4>(3) << turned.w(), turned.x(), turned.y(), turned.z();
  v[3] = 0.1;  // ω_x in the base frame = world y after the turn
  v[0] = 0.2;  // ṗ_x in world
  model->integrate(q, v, 1.0, q1);
  const Eigen::Quaterniond r(q1[3], q1[4], q1[5], q1[6]);
  const Eigen::AngleAxisd delta(turned.inverse() * r);
  EXPECT_NEAR(delta.angle(), 0.1, 1e-12);
  EXPECT_LT((turned * delta.axis() - Eigen::Vector3d::UnitY()).norm(), 1e-9);
  EXPECT_NEAR(q1[0] - q[0], 0.2, 1e-12);
}

}  // namespace

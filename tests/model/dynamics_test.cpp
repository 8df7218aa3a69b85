// Mass matrix, nonlinear terms and gravity against MuJoCo's inverse dynamics and the potential energy.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "common/finite_difference.h"
#include "common/test_utils.h"
#include "model/model_fixture.h"

namespace {

using mot::model::mujoco::MujocoModel;

class DynamicsTest : public mot::testing::ModelTest, public ::testing::WithParamInterface<std::string> {};

TEST_P(DynamicsTest, MassMatrixNonlinearTermsGravity) {
  auto model = MujocoModel::fromUrdf(mot::testing::modelPath(GetParam()));
  const int nv = model->nv();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  mjData* reference = mj_makeData(model->mujocoModel());
  Eigen::MatrixXd M(nv, nv);
  Eigen::VectorXd h(nv), g(nv);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = mot::testing::randomConfiguration(*model, rng);
    Eigen::VectorXd v(nv), a(nv);
    for (int i = 0; i < nv; ++i) v[i] = u(rng), a[i] = u(rng);
    model->setJointPosition(q);
    model->setJointVelocity(v);
    model->update();
    model->getInertiaMatrix(M);
    model->getNonlinearTerms(h);
    model->getGravity(g);

    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "M not positive definite";

    // MuJoCo's inverse dynamics on its own data: τ = M a + h.
    Eigen::Map<Eigen::VectorXd>(reference->qpos, model->nq()) = q;
    Eigen::Map<Eigen::VectorXd>(reference->qvel, nv) = v;
    Eigen::Map<Eigen::VectorXd>(reference->qacc, nv) = a;
    mj_inverse(model->mujocoModel(), reference);
    const Eigen::VectorXd tau = Eigen::Map<const Eigen::VectorXd>(reference->qfrc_inverse, nv);
    EXPECT_LT((M * a + h - tau).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau.cwiseAbs().maxCoeff()));

    // g = ∂U/∂q with U = −m gᵀ c(q).
    const Eigen::MatrixXd dU = mot::testing::finiteDifference(*model, q, [](const mot::model::ModelInterface& mm) {
      Eigen::Vector3d c;
      mm.getCOM(c);
      return Eigen::VectorXd::Constant(1, -mm.getMass() * mm.gravityVector().dot(c));
    });
    EXPECT_LT((g - dU.row(0).transpose()).cwiseAbs().maxCoeff(), 1e-6 * (1 + g.cwiseAbs().maxCoeff()));

    // Gravity is the nonlinear term at rest.
    model->setJointVelocity(Eigen::VectorXd::Zero(nv));
    model->update();
    model->getNonlinearTerms(h);
    EXPECT_LT((h - g).cwiseAbs().maxCoeff(), 1e-9 * (1 + g.cwiseAbs().maxCoeff()));
  }
  mj_deleteData(reference);
}

INSTANTIATE_TEST_SUITE_P(Robots, DynamicsTest,
                         ::testing::Values("coman/coman_floating_base.urdf", "bigman/bigman.urdf", "panda/panda.urdf"),
                         [](const auto& info) { return info.param.substr(0, info.param.find('/')); });

}  // namespace

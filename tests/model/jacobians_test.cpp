// Every Jacobian equals a central finite difference of its pose / position / momentum, on COMAN (floating
// base), WALK-MAN and Panda, at 20 random configurations each, to 1e-6.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/finite_difference.h"
#include "common/test_utils.h"
#include "model/model_fixture.h"
#include "mot/model/mujoco/mujoco_model.h"

namespace {

using mot::model::ModelInterface;
using mot::model::mujoco::MujocoModel;
using mot::testing::finiteDifference;
using mot::testing::finiteDifferencePose;
using mot::testing::modelPath;

constexpr int kConfigurations = 20;
constexpr double kTolerance = 1e-6;

struct Case {
  std::string file;
  std::vector<std::string> links;  // links to check
  std::string base;                // base link for the relative Jacobian
};

class JacobianTest : public mot::testing::ModelTest, public ::testing::WithParamInterface<Case> {};

Eigen::VectorXd randomVelocity(int nv, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(nv);
  for (int i = 0; i < nv; ++i) v[i] = u(rng);
  return v;
}

// Angular momentum about the CoM from per-body quantities, with body velocities by finite differences:
// an independent route to A_G v (sums over bodies instead of composite inertias).
Eigen::Matrix<double, 6, 1> momentumByBodies(MujocoModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const double h = 1e-6;
  const mjModel* m = model.mujocoModel();
  const mjData* d = model.mujocoData();
  Eigen::VectorXd qp(model.nq()), qm(model.nq());
  model.integrate(q, v, h, qp);
  model.integrate(q, v, -h, qm);
  std::vector<Eigen::Vector3d> cp, cm;
  std::vector<Eigen::Matrix3d> Rp, Rm;
  for (const auto* qq : {&qp, &qm}) {
    model.setJointPosition(*qq);
    model.update();
    for (int b = 0; b < m->nbody; ++b) {
      (qq == &qp ? cp : cm).emplace_back(Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b));
      (qq == &qp ? Rp : Rm).emplace_back(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b));
    }
  }
  model.setJointPosition(q);
  model.update();
  Eigen::Vector3d c;
  model.getCOM(c);
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  for (int b = 1; b < m->nbody; ++b) {
    const double mass = m->body_mass[b];
    const Eigen::Vector3d cdot = (cp[b] - cm[b]) / (2 * h);
    const Eigen::Vector3d omega = mot::testing::rotationLog(Rp[b] * Rm[b].transpose()) / (2 * h);
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
    const Eigen::Vector3d ci = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
    const Eigen::Matrix3d I = R * Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
    out.head<3>() += mass * cdot;
    out.tail<3>() += I * omega + mass * (ci - c).cross(cdot);
  }
  return out;
}

TEST_P(JacobianTest, MatchFiniteDifferences) {
  const Case& c = GetParam();
  auto model = MujocoModel::fromUrdf(modelPath(c.file));
  std::mt19937 rng(42);
  const int nv = model->nv();
  const int base = model->linkId(c.base);
  Eigen::MatrixXd J(6, nv), Jc(3, nv), A(6, nv);
  for (int k = 0; k < kConfigurations; ++k) {
    const Eigen::VectorXd q = mot::testing::randomConfiguration(*model, rng);
    const Eigen::VectorXd v = randomVelocity(nv, rng);
    model->setJointPosition(q);
    model->setJointVelocity(v);
    model->update();
    for (const auto& name : c.links) {
      const int link = model->linkId(name);
      model->getJacobian(link, J);
      const Eigen::MatrixXd fd = finiteDifferencePose(*model, q, [&](const ModelInterface& mm) {
        Eigen::Isometry3d T;
        mm.getPose(link, T);
        return T;
      });
      EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), kTolerance) << name << " at configuration " << k;

      // A point offset on the link.
      const Eigen::Vector3d offset(0.05, -0.02, 0.1);
      model->getJacobian(link, offset, J);
      const Eigen::MatrixXd fd_point = finiteDifferencePose(*model, q, [&](const ModelInterface& mm) {
        Eigen::Isometry3d T;
        mm.getPose(link, T);
        T.translation() = T * offset;
        return T;
      });
      EXPECT_LT((J - fd_point).cwiseAbs().maxCoeff(), kTolerance) << name << " (offset) at configuration " << k;

      // Relative to the base link, expressed in the base frame: d/dt of base_T_link.
      model->getRelativeJacobian(link, base, J);
      Eigen::Isometry3d T0;
      model->getPose(link, base, T0);
      const Eigen::MatrixXd fd_rel = finiteDifferencePose(*model, q, [&](const ModelInterface& mm) {
        Eigen::Isometry3d T;
        mm.getPose(link, base, T);
        return T;
      });
      EXPECT_LT((J - fd_rel).cwiseAbs().maxCoeff(), kTolerance) << name << " w.r.t. " << c.base << " at configuration " << k;

      // J̇ v: derivative of J(q(t)) v along q̇ = v.
      mot::model::Vector6d jdot_v;
      model->getJdotTimesV(link, jdot_v);
      const double h = 1e-6;
      Eigen::VectorXd qp(model->nq()), qm(model->nq());
      model->integrate(q, v, h, qp);
      model->integrate(q, v, -h, qm);
      Eigen::MatrixXd Jp(6, nv), Jm(6, nv);
      model->setJointPosition(qp);
      model->update();
      model->getJacobian(link, Jp);
      model->setJointPosition(qm);
      model->update();
      model->getJacobian(link, Jm);
      model->setJointPosition(q);
      model->update();
      EXPECT_LT((jdot_v - (Jp - Jm) * v / (2 * h)).cwiseAbs().maxCoeff(), 1e-5 * (1 + jdot_v.norm()))
          << name << " J̇v at configuration " << k;
    }

    // CoM Jacobian and its J̇v.
    model->getCOMJacobian(Jc);
    const Eigen::MatrixXd fd_com = finiteDifference(*model, q, [](const ModelInterface& mm) {
      Eigen::Vector3d com;
      mm.getCOM(com);
      return Eigen::VectorXd(com);
    });
    EXPECT_LT((Jc - fd_com).cwiseAbs().maxCoeff(), kTolerance) << "CoM at configuration " << k;
    Eigen::Vector3d com_velocity, com_jdot_v;
    model->getCOMVelocity(com_velocity);
    EXPECT_LT((com_velocity - Jc * v).norm(), 1e-12);
    model->getCOMJdotTimesV(com_jdot_v);
    const Eigen::MatrixXd fd_com_dot = finiteDifference(*model, q, [&](const ModelInterface& mm) {
      Eigen::MatrixXd Jq(3, nv);
      mm.getCOMJacobian(Jq);
      return Eigen::VectorXd(Jq * v);
    });
    // finiteDifference differentiates along each e_i; contract with v for the derivative along v.
    EXPECT_LT((com_jdot_v - fd_com_dot * v).norm(), 1e-5 * (1 + com_jdot_v.norm())) << "CoM J̇v at configuration " << k;

    // Centroidal momentum matrix: linear part = m · J_com; the whole against per-body momenta.
    model->setJointVelocity(v);
    model->update();
    model->getCentroidalMomentumMatrix(A);
    EXPECT_LT((A.topRows<3>() - model->getMass() * fd_com).cwiseAbs().maxCoeff(), kTolerance * model->getMass());
    mot::model::Vector6d momentum;
    model->getCentroidalMomentum(momentum);
    EXPECT_LT((momentum - A * v).norm(), 1e-10);
    const auto by_bodies = momentumByBodies(*model, q, v);
    EXPECT_LT((A * v - by_bodies).cwiseAbs().maxCoeff(), 1e-6 * (1 + by_bodies.norm())) << "momentum at configuration " << k;
    model->setJointVelocity(v);
    model->update();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, JacobianTest,
    ::testing::Values(Case{"coman/coman_floating_base.urdf", {"l_sole", "r_sole", "l_wrist", "r_wrist", "Waist"}, "Waist"},
                      Case{"bigman/bigman.urdf", {"l_sole", "r_wrist", "LSoftHand", "multisense/head"}, "DWYTorso"},
                      Case{"panda/panda.urdf", {"panda_hand_tcp", "panda_link4", "panda_leftfinger"}, "panda_link2"}),
    [](const auto& info) { return info.param.file.substr(0, info.param.file.find('/')); });

}  // namespace

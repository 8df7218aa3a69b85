#include "common/finite_difference.h"

#include "common/test_utils.h"

namespace mot::testing {

namespace {

void setState(mot::model::ModelInterface& model, const Eigen::VectorXd& q) {
  model.setJointPosition(q);
  model.update();
}

}  // namespace

Eigen::MatrixXd finiteDifference(mot::model::ModelInterface& model, const Eigen::VectorXd& q,
                                 const std::function<Eigen::VectorXd(const mot::model::ModelInterface&)>& f, double h) {
  const Eigen::VectorXd v0 = model.getJointVelocity();
  Eigen::MatrixXd J;
  Eigen::VectorXd qp(model.nq()), qm(model.nq()), e = Eigen::VectorXd::Zero(model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    e.setZero();
    e[i] = 1;
    model.integrate(q, e, h, qp);
    model.integrate(q, e, -h, qm);
    setState(model, qp);
    const Eigen::VectorXd fp = f(model);
    setState(model, qm);
    const Eigen::VectorXd fm = f(model);
    if (i == 0) J.resize(fp.size(), model.nv());
    J.col(i) = (fp - fm) / (2 * h);
  }
  model.setJointVelocity(v0);
  setState(model, q);
  return J;
}

Eigen::MatrixXd finiteDifferencePose(mot::model::ModelInterface& model, const Eigen::VectorXd& q,
                                     const std::function<Eigen::Isometry3d(const mot::model::ModelInterface&)>& f,
                                     double h) {
  Eigen::MatrixXd J(6, model.nv());
  Eigen::VectorXd qp(model.nq()), qm(model.nq()), e = Eigen::VectorXd::Zero(model.nv());
  for (int i = 0; i < model.nv(); ++i) {
    e.setZero();
    e[i] = 1;
    model.integrate(q, e, h, qp);
    model.integrate(q, e, -h, qm);
    setState(model, qp);
    const Eigen::Isometry3d Tp = f(model);
    setState(model, qm);
    const Eigen::Isometry3d Tm = f(model);
    J.col(i).head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
    J.col(i).tail<3>() = rotationLog(Tp.linear() * Tm.linear().transpose()) / (2 * h);
  }
  setState(model, q);
  return J;
}

}  // namespace mot::testing

#include "common/knee_conflict.h"

#include "common/test_utils.h"
#include "mot/constraints/constant.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::testing {

KneeConflict::KneeConflict(double equality_fraction, double limit_scale)
    : model(mot::model::loadModel(modelPath("coman/coman_floating_base.urdf"))) {
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  model->setJointPosition(q);
  model->update();
  const int nv = model->nv(), knee = model->jointIndexV("LKneeSag");
  v_max = model->vMax()[knee];
  auto posture = std::make_shared<mot::tasks::velocity::Postural>(model);
  auto limits = std::make_shared<mot::constraints::velocity::VelocityLimits>(model, limit_scale, "VelocityLimits");
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(1, nv);
  A(0, knee) = 1.0;
  const Eigen::VectorXd side = Eigen::VectorXd::Constant(1, equality_fraction * v_max);
  auto equality = std::make_shared<mot::constraints::Constant>("KneeEquality", A, side, side);
  stack = std::make_unique<mot::stack::AutoStack>(mot::stack::Stack(posture << equality) << limits);
  stack->update();
}

}  // namespace mot::testing

#include "common/id_problem.h"

#include <cmath>

#include "common/test_utils.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/stack/stack.h"
#include "mot/tasks/sub_task.h"

namespace mot::testing {

Eigen::VectorXd IdProblem::standingPose(const mot::model::ModelInterface& model) {
  Eigen::VectorXd q(model.nq());
  model.neutral(q);
  const double bend = 0.25;  // rad: hip pitch −bend, knee 2·bend, ankle pitch −bend keeps the soles level
  q[model.jointIndexQ("LHipSag")] = -bend;
  q[model.jointIndexQ("RHipSag")] = -bend;
  q[model.jointIndexQ("LKneeSag")] = 2 * bend;
  q[model.jointIndexQ("RKneeSag")] = 2 * bend;
  q[model.jointIndexQ("LAnkSag")] = -bend;
  q[model.jointIndexQ("RAnkSag")] = -bend;
  return q;
}

Eigen::VectorXd IdProblem::rocksPose(const mot::model::ModelInterface& model) {
  Eigen::VectorXd q(model.nq());
  model.neutral(q);
  q[model.jointIndexQ("LAnkLat")] = M_PI / 4;
  q[model.jointIndexQ("RAnkLat")] = -M_PI / 4;
  return q;
}

IdProblem::IdProblem(const Options& o, const Eigen::VectorXd& q0) {
  namespace acc = mot::tasks::acceleration;
  model = mot::model::loadModel(modelPath("coman/coman_floating_base.urdf"));
  const Eigen::VectorXd q = q0.size() ? q0 : standingPose(*model);
  model->setJointPosition(q);
  model->setJointVelocity(Eigen::VectorXd::Zero(model->nv()));
  model->update();
  contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
  layout = mot::stack::Layout::inverseDynamics(*model, *contacts);

  left = std::make_shared<acc::Contact>(model, "l_sole");
  right = std::make_shared<acc::Contact>(model, "r_sole");
  com = std::make_shared<acc::CoM>(model);
  com->setGains(o.com_kp);
  if (o.com_legs_only) {
    std::vector<bool> mask(static_cast<std::size_t>(model->nv()), false);
    for (int i = 0; i < 6; ++i) mask[static_cast<std::size_t>(i)] = true;  // the floating base
    for (const char* side : {"L", "R"})
      for (const char* joint : {"HipSag", "HipLat", "HipYaw", "KneeSag", "AnkSag", "AnkLat"})
        mask[static_cast<std::size_t>(model->jointIndexV(std::string(side) + joint))] = true;
    com->setActiveJointsMask(mask);
  }
  posture = std::make_shared<acc::Postural>(model);
  posture->setGains(o.posture_kp);
  dynamics = std::make_shared<acc::DynamicFeasibility>(model, contacts);
  torque_limits = std::make_shared<mot::constraints::acceleration::TorqueLimits>(model, contacts);
  cones = std::make_shared<mot::constraints::force::FrictionCones>(contacts, o.mu, o.cone);
  cop = std::make_shared<mot::constraints::force::CoP>(
      contacts, mot::constraints::force::Rectangle{-o.foot_x / 2, o.foot_x / 2, -o.foot_y / 2, o.foot_y / 2});
  auto regularization = std::make_shared<mot::tasks::force::Regularization>(contacts, 1e-4);

  const auto& x = layout;
  auto feet = x(left) + x(right);
  if (o.upright) {
    pelvis = std::make_shared<acc::Cartesian>(model, "Waist", "world", "Upright");
    pelvis->setGains(o.com_kp);
    feet = feet + x(std::make_shared<mot::tasks::SubTask>(pelvis, std::vector<int>{3, 4, 5}));
  }
  auto s = feet / x(com) / (x(posture) + x(regularization)) <<
           x(std::make_shared<mot::constraints::TaskToConstraint>(dynamics));
  if (o.joint_limits_a_max > 0) {
    joint_limits = std::make_shared<mot::constraints::acceleration::JointLimits>(model, 0.001, o.joint_limits_a_max);
    Eigen::VectorXd lo = model->qMin(), hi = model->qMax();
    lo.tail(model->nq() - 7).array() += o.joint_limits_margin;  // COMAN's ranges are all wider than 4 margins
    hi.tail(model->nq() - 7).array() -= o.joint_limits_margin;
    joint_limits->setLimits(lo, hi);
    s = s << x(joint_limits);
  }
  s = s << x(torque_limits) << x(cop);
  if (o.cones) s = s << x(cones);
  stack = std::make_unique<mot::stack::AutoStack>(s);
}

mot::sim::Options IdProblem::torqueSimOptions() {
  mot::sim::Options o;
  o.actuation = mot::sim::Actuation::Torque;
  o.contact_links = {"l_sole", "r_sole"};
  o.foot_size = Eigen::Vector2d(Options().foot_x, Options().foot_y);
  return o;
}

mot::solvers::IhqpOptions IdProblem::solverOptions() {
  mot::solvers::IhqpOptions options;
  options.regularization = 1e-12;
  return options;
}

}  // namespace mot::testing

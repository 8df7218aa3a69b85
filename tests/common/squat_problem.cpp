#include "common/squat_problem.h"

#include <algorithm>

#include "mot/tasks/aggregated.h"

namespace mot::testing {

SquatProblem::SquatProblem(const std::string& models_dir) {
  using namespace mot::tasks::velocity;
  model = mot::model::loadModel(models_dir + "/coman/coman_floating_base.urdf");
  q0.resize(model->nq());
  model->neutral(q0);
  for (const char* knee : {"LKneeSag", "RKneeSag"}) q0[model->jointIndexQ(knee)] = 1.0;
  for (const char* hip : {"LHipSag", "RHipSag"}) q0[model->jointIndexQ(hip)] = -0.5;
  for (const char* ankle : {"LAnkSag", "RAnkSag"}) q0[model->jointIndexQ(ankle)] = -0.5;
  model->setJointPosition(q0);
  model->update();
  lfoot = std::make_shared<Cartesian>(model, "l_sole", "world", "LFoot");
  rfoot = std::make_shared<Cartesian>(model, "r_sole", "world", "RFoot");
  com = std::make_shared<CoM>(model);
  lwrist = std::make_shared<Cartesian>(model, "l_wrist", "Waist", "LWrist");
  rwrist = std::make_shared<Cartesian>(model, "r_wrist", "Waist", "RWrist");
  posture = std::make_shared<Postural>(model);
  joint_limits = std::make_shared<mot::constraints::velocity::JointLimits>(model, kDt);
  velocity_limits = std::make_shared<mot::constraints::velocity::VelocityLimits>(model);
  for (auto* t : {lfoot.get(), rfoot.get(), lwrist.get(), rwrist.get()}) t->setLambda(50.0);
  com->setLambda(50.0);
  posture->setLambda(5.0);
  com0 = com->reference();
  stack = std::make_unique<mot::stack::AutoStack>(((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits
                                                                                                         << velocity_limits);
  stack->update();
}

void SquatProblem::setTime(double t) {
  const double s = std::clamp(t / kRampTime, 0.0, 1.0);
  const double rate = t < kRampTime ? (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / kRampTime : 0.0;
  const double r = 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
  com->setReference(com0 - Eigen::Vector3d(0, 0, kDepth * r), Eigen::Vector3d(0, 0, -kDepth * rate));
}

void SquatProblem::update(const Eigen::VectorXd& q) {
  model->setJointPosition(q);
  model->update();
  stack->update();
}

}  // namespace mot::testing

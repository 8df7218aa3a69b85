#pragma once
// The founding paper's squat stack on COMAN (floating base), its Listing 1:
//
//     ((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits
//
// feet fixed in the world, the CoM lowered 0.2 m over 4 s by a minimum-jerk ramp, wrists kept w.r.t. the
// Waist, posture last; 1 kHz; from a crouched start (knees bent 1 rad), so the squat pushes the knees into
// their limit. The one copy in the repository: examples/squat_paper.cpp runs it, the tests and benchmarks reuse it
// (tests/common/squat_problem.h), and examples/squat_paper.yaml is the same problem as a file (held equal by
// tests/io/equivalence_test.cpp).
#include <algorithm>
#include <memory>
#include <string>

#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/model/model_interface.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::examples {

struct PaperSquat {
  static constexpr double kDt = 0.001, kRampTime = 4.0, kDepth = 0.2;

  std::shared_ptr<mot::model::ModelInterface> model;
  Eigen::VectorXd q0;  ///< the crouched start (knees 1 rad)
  std::shared_ptr<mot::tasks::velocity::Cartesian> lfoot, rfoot, lwrist, rwrist;
  std::shared_ptr<mot::tasks::velocity::CoM> com;
  std::shared_ptr<mot::tasks::velocity::Postural> posture;
  std::shared_ptr<mot::constraints::velocity::JointLimits> joint_limits;
  std::shared_ptr<mot::constraints::velocity::VelocityLimits> velocity_limits;
  std::unique_ptr<mot::stack::AutoStack> stack;
  Eigen::Vector3d com0;  ///< the CoM at q0, where the ramp starts

  /// Loads COMAN from `models_dir` and builds the stack at q0 (the model left there, updated).
  explicit PaperSquat(const std::string& models_dir) {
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
    stack = std::make_unique<mot::stack::AutoStack>(((lfoot + rfoot) / com / (lwrist + rwrist) / posture)
                                                    << joint_limits << velocity_limits);
    stack->update();
  }

  /// The minimum-jerk ramp 0 → 1 over [0, kRampTime] at time t, and its rate (1/s).
  static double ramp(double t, double& rate) {
    const double s = std::clamp(t / kRampTime, 0.0, 1.0);
    rate = t < kRampTime ? (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / kRampTime : 0.0;
    return 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
  }
  /// Sets the CoM reference of time t (the ramp kDepth down, with its velocity).
  void setTime(double t) {
    double rate = 0.0;
    const double s = ramp(t, rate);
    com->setReference(com0 - Eigen::Vector3d(0, 0, kDepth * s), Eigen::Vector3d(0, 0, -kDepth * rate));
  }
  /// model.setJointPosition(q), model.update(), stack.update().
  void update(const Eigen::VectorXd& q) {
    model->setJointPosition(q);
    model->update();
    stack->update();
  }
};

}  // namespace mot::examples

#pragma once
// The founding paper's squat stack on COMAN (floating base), built in C++ exactly as examples/squat.cpp:
//     ((LFoot + RFoot) / CoM / (LWrist + RWrist) / Posture) << JointLimits << VelocityLimits
// Shared by the scenario tests, the allocation test and the benchmarks.
#include <memory>
#include <string>

#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/model/model_interface.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::testing {

struct SquatProblem {
  static constexpr double kDt = 0.001, kRampTime = 4.0, kDepth = 0.2;

  std::shared_ptr<mot::model::ModelInterface> model;
  Eigen::VectorXd q0;  ///< the crouched start (knees 1 rad)
  std::shared_ptr<mot::tasks::velocity::Cartesian> lfoot, rfoot, lwrist, rwrist;
  std::shared_ptr<mot::tasks::velocity::CoM> com;
  std::shared_ptr<mot::tasks::velocity::Postural> posture;
  std::shared_ptr<mot::constraints::velocity::JointLimits> joint_limits;
  std::shared_ptr<mot::constraints::velocity::VelocityLimits> velocity_limits;
  std::unique_ptr<mot::stack::AutoStack> stack;
  Eigen::Vector3d com0;

  /// Loads COMAN from `models_dir` (default: ../shared/models) and builds the stack at q0.
  explicit SquatProblem(const std::string& models_dir = MOT_MODELS_DIR);
  /// Sets the CoM reference of time t (minimum-jerk ramp 0.2 m down over 4 s, with its velocity).
  void setTime(double t);
  /// model.setJointPosition(q), model.update(), stack.update().
  void update(const Eigen::VectorXd& q);
};

}  // namespace mot::testing

#pragma once
// AccelerationTask: the base of the acceleration-level tasks (x's block `qddot`, nv, rad/s² or m/s²).
//
//     A q̈ = b,   b = ÿ_ref + K_d (ẏ_ref − ẏ) + K_p e − J̇ v        (a PD law on the task's coordinate y)
//
// so that, solved exactly, the error obeys ë + K_d ė + K_p e = 0. K_p in 1/s², K_d in 1/s; the default
// K_d = 2 √K_p is critical damping. The task declares the block `qddot` (mot/common/blocks.h): in an
// inverse-dynamics problem a layout places it (mot/stack/layout.h). λ (Task::lambda) is not used.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::acceleration {

class AccelerationTask : public Task {
 public:
  double kp() const { return kp_; }
  double kd() const { return kd_; }
  /// K_p ≥ 0 (1/s²) and K_d = 2 √K_p.
  void setGains(double kp);
  /// K_p ≥ 0 (1/s²), K_d ≥ 0 (1/s); throws std::invalid_argument otherwise.
  void setGains(double kp, double kd);

 protected:
  AccelerationTask(std::string name, int rows, model::ModelRef model, double kp);
  const model::ModelInterface& model_;
  double kp_ = 0.0, kd_ = 0.0;
};

}  // namespace mot::tasks::acceleration

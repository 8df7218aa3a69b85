#include "mot/tasks/acceleration/acceleration_task.h"

#include <cmath>
#include <stdexcept>

namespace mot::tasks::acceleration {

AccelerationTask::AccelerationTask(std::string name, int rows, model::ModelRef model, double kp)
    : Task(std::move(name), rows, model->nv()), model_(model) {
  keepAlive(model.ptr());
  setBlocks({{kAccelerationBlock, model->nv()}});
  setGains(kp);
}

void AccelerationTask::setGains(double kp) { setGains(kp, 2.0 * std::sqrt(std::max(kp, 0.0))); }

void AccelerationTask::setGains(double kp, double kd) {
  if (!(kp >= 0) || !(kd >= 0) || !std::isfinite(kp) || !std::isfinite(kd))
    throw std::invalid_argument("task '" + name() + "': gains kp, kd must be finite and >= 0");
  kp_ = kp;
  kd_ = kd;
}

}  // namespace mot::tasks::acceleration

#pragma once
// MinimumVelocity: the smallest velocity, a regularisation (usually the last level).
//
//     A = I (n x n),  b = 0          cost ½ ‖v‖²  (rad/s, m/s)
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class MinimumVelocity : public Task {
 public:
  using Ptr = std::shared_ptr<MinimumVelocity>;

  explicit MinimumVelocity(int n, std::string name = "minimum_velocity");
  explicit MinimumVelocity(model::ModelRef model, std::string name = "minimum_velocity")
      : MinimumVelocity(model->nv(), std::move(name)) {}

 protected:
  void computeAB() override;
};

}  // namespace mot::tasks::velocity

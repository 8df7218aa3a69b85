#pragma once
// MinimumAcceleration: stay close to the previous solution (smoothness; ≈ minimum joint acceleration).
//
//     A = I (n x n),  b = x_prev          cost ½ ‖v − v_prev‖² = ½ dt² ‖v̇‖²  (first-order)
//
// x_prev is the previous cycle's applied solution. It reaches the task through the after-solve hook
// (AutoStack::afterSolve, once per cycle; it starts at zero), so no loop has to feed it by hand. It is not
// read from the model, whose velocity may be a measured one.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class MinimumAcceleration : public Task {
 public:
  using Ptr = std::shared_ptr<MinimumAcceleration>;

  explicit MinimumAcceleration(int n, std::string name = "minimum_acceleration");
  explicit MinimumAcceleration(model::ModelRef model, std::string name = "minimum_acceleration")
      : MinimumAcceleration(model->nv(), std::move(name)) {}

  /// Size n (throws otherwise). Takes effect at the next update(). The after-solve hook calls it.
  void setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x);
  void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) override { setPreviousSolution(x); }
  const Eigen::VectorXd& previousSolution() const { return previous_; }

 protected:
  void computeAB() override;

 private:
  Eigen::VectorXd previous_;
};

}  // namespace mot::tasks::velocity

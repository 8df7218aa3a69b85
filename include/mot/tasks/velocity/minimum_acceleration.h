#pragma once
// MinimumAcceleration: stay close to the previous solution (smoothness; ≈ minimum joint acceleration).
//
//     A = I (n x n),  b = x_prev          cost ½ ‖v − v_prev‖² = ½ dt² ‖v̇‖²  (first-order)
//
// x_prev is the previous cycle's solution: pass it with setPreviousSolution() after each solve (it starts
// at zero). It is not read from the model, whose velocity may be a measured one.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class MinimumAcceleration : public Task {
 public:
  using Ptr = std::shared_ptr<MinimumAcceleration>;

  explicit MinimumAcceleration(int n, std::string name = "minimum_acceleration");
  explicit MinimumAcceleration(const model::ModelInterface& model, std::string name = "minimum_acceleration")
      : MinimumAcceleration(model.nv(), std::move(name)) {}

  /// Size n (throws otherwise). Takes effect at the next update().
  void setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x);
  const Eigen::VectorXd& previousSolution() const { return previous_; }

 protected:
  void computeAB() override;

 private:
  Eigen::VectorXd previous_;
};

}  // namespace mot::tasks::velocity

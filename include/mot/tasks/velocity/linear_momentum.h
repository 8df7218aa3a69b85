#pragma once
// LinearMomentum: the robot's linear momentum P = m ċ.
//
//     A = A_G,lin  (= m J_com)    3 x nv, the linear rows of the centroidal momentum matrix (world frame)
//     b = P_ref                   kg m/s (default 0)
//
// P = A_G,lin v is linear in v, so the task is exact (no gain).
#include "mot/common/checks.h"
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class LinearMomentum : public Task {
 public:
  using Ptr = std::shared_ptr<LinearMomentum>;

  explicit LinearMomentum(const model::ModelInterface& model, std::string name = "linear_momentum");

  void setReference(const Eigen::Vector3d& P_ref) {
    requireFinite(P_ref, "velocity::LinearMomentum", name(), "the reference");
    reference_ = P_ref;
  }
  const Eigen::Vector3d& reference() const { return reference_; }

 protected:
  void computeAB() override;

 private:
  const model::ModelInterface& model_;
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();
  Eigen::MatrixXd AG_;  // 6 x nv
};

}  // namespace mot::tasks::velocity

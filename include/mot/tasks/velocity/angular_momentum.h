#pragma once
// AngularMomentum: the robot's angular momentum about its CoM.
//
//     A = A_G,ang         3 x nv, the angular rows of the centroidal momentum matrix (world-aligned)
//     b = L_ref           kg m²/s (default 0: no angular momentum, the usual balance regulariser)
//
// L = A_G,ang v is linear in v, so the task is exact (no gain).
#include "mot/common/checks.h"
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class AngularMomentum : public Task {
 public:
  using Ptr = std::shared_ptr<AngularMomentum>;

  explicit AngularMomentum(const model::ModelInterface& model, std::string name = "angular_momentum");

  void setReference(const Eigen::Vector3d& L_ref) {
    requireFinite(L_ref, "velocity::AngularMomentum", name(), "the reference");
    reference_ = L_ref;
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

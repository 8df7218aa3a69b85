#pragma once
// Gaze: point an axis of a link (a camera's optical axis) at a target point.
//
//     u = p_t − p                  target relative to the link origin (world frame, m)
//     s = Rᵀ u / ‖u‖               unit direction of the target in the link frame (the task quantity)
//     A = ∂s/∂v = (I − s sᵀ)/‖u‖ · Rᵀ (−J_p + [u]× J_ω)       3 x nv (rank ≤ 2: rotation about s is free)
//     b = λ e,  e = θ · t          θ = angle between s and the axis a (rad), t the unit tangent at s towards a
//
// J_p, J_ω: world-aligned Jacobian of the link origin; p, R its pose. At e = 0 the axis points at the target.
// e is the geodesic error on the sphere, so s follows a great circle to a. λ in 1/s; units of b: 1/s.
#include "mot/common/checks.h"
#include <string_view>

#include "mot/model/model_interface.h"
#include "mot/tasks/frame_feature.h"
#include "mot/tasks/gaze_rows.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Gaze : public Task {
 public:
  using Ptr = std::shared_ptr<Gaze>;

  /// `axis`: the gazing axis in the link frame (normalised here; default x, a camera's forward axis).
  /// `name`: empty for the link's name.
  Gaze(model::ModelRef model, std::string_view link, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitX(),
       std::string name = "");

  /// Target point in the world frame (m). Starts 1 m ahead along the axis at construction.
  void setTarget(const Eigen::Vector3d& target_world) {
    requireFinite(target_world, "velocity::Gaze", name(), "the target");
    target_ = target_world;
  }
  const Eigen::Vector3d& target() const { return target_; }
  /// s (link frame) and e at the last update.
  const Eigen::Vector3d& direction() const { return s_; }
  const Eigen::Vector3d& error() const { return error_; }
  /// Introspection (Task): the error.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }

 protected:
  void computeAB() override;

 private:
  FrameFeature feature_;  // the link's pose and J (mot/tasks/frame_feature.h)
  GazeRows rows_;          // s and its Jacobian, shared with acceleration::Gaze (mot/tasks/gaze_rows.h)
  Eigen::Vector3d axis_, target_ = Eigen::Vector3d::Zero(), s_ = Eigen::Vector3d::Zero(),
                         error_ = Eigen::Vector3d::Zero();
  Eigen::MatrixXd B_;  // 3 x nv
};

}  // namespace mot::tasks::velocity

#pragma once
// acceleration::Gaze: point an axis of a link (a camera's optical axis) at a target point, at acceleration
// level: the direction s of mot/tasks/velocity/gaze.h under a PD law on the sphere.
//
//     w = Rᵀ (p_t − p),  s = w / ‖w‖        the target's direction in the link frame (p, R: the link's pose)
//     ẇ = B v,           B = Rᵀ (−J_p + [u]× J_ω),  u = p_t − p        (J, J̇v: mot/tasks/frame_feature.h)
//     ṡ = A v,           A = (I − s sᵀ) B / ‖w‖                          3 x nv (rank ≤ 2)
//     A q̈ = K_p e − K_d ṡ − c                                         1/s²
//     e = θ t                               the geodesic error from s to the axis (mot::sphereError)
//
// c is the tangent part of s̈ at q̈ = 0. With ṗ, ω the link's twist, a, α its J̇v (world) and z = −ṗ + u × ω:
//     ẅ = B q̈ + c_w,                        c_w = Rᵀ (−ω × z − a − ṗ × ω + u × α)
//     s̈ = A q̈ + (I − s sᵀ) c_w / ‖w‖ − (2 ṙ ṡ + (ṡᵀẇ) s) / ‖w‖,    ṙ = sᵀẇ
//     c = (I − s sᵀ) c_w / ‖w‖ − 2 ṙ ṡ / ‖w‖
// s̈'s part along s (−|ṡ|², s stays unit) is left out: A's rows are tangent, so no q̈ could meet it, and b
// asking it would be a row no solution holds. (tests/tasks/acceleration_gaze_test.cpp checks c against
// finite differences of A v.) Gains:
// acceleration_task.h (default K_p = 100/s²). The target is fixed in the world; it starts 1 m ahead along
// the axis. A target at the link origin leaves the direction undefined: the rows are then 0.
#include <string_view>

#include "mot/common/checks.h"
#include "mot/tasks/acceleration/acceleration_task.h"
#include "mot/tasks/frame_feature.h"
#include "mot/tasks/gaze_rows.h"

namespace mot::tasks::acceleration {

class Gaze : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<Gaze>;

  /// `axis`: the gazing axis in the link frame (normalised here; default x, a camera's forward axis).
  /// Unknown links throw with the closest names; a zero axis throws.
  /// `name`: empty for the link's name.
  Gaze(model::ModelRef model, std::string_view link, const Eigen::Vector3d& axis = Eigen::Vector3d::UnitX(),
       std::string name = "");

  /// Target point in the world frame (m), finite.
  void setTarget(const Eigen::Vector3d& target_world) {
    requireFinite(target_world, "acceleration::Gaze", name(), "the target");
    target_ = target_world;
  }
  const Eigen::Vector3d& target() const { return target_; }
  const Eigen::Vector3d& axis() const { return axis_; }
  /// s (link frame), e and ṡ at the last update.
  const Eigen::Vector3d& direction() const { return s_; }
  const Eigen::Vector3d& error() const { return error_; }
  const Eigen::Vector3d& directionRate() const { return s_dot_; }
  int link() const { return feature_.link(); }

  /// Introspection (Task): the error.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }

 protected:
  void computeAB() override;

 private:
  FrameFeature feature_;
  GazeRows rows_;  // s and its Jacobian, shared with velocity::Gaze (mot/tasks/gaze_rows.h)
  Eigen::Vector3d axis_, target_, s_ = Eigen::Vector3d::Zero(), error_ = Eigen::Vector3d::Zero(),
                                  s_dot_ = Eigen::Vector3d::Zero();
  Eigen::MatrixXd B_;  // 3 x nv
};

}  // namespace mot::tasks::acceleration

#pragma once
// The rows both Gaze tasks share (mot/tasks/velocity/gaze.h, mot/tasks/acceleration/gaze.h): the direction of a
// world target seen from a link and its Jacobian,
//
//     u = p_t − p,   d = ‖u‖,   s = Rᵀ u / d,   ∂s/∂v = P B,   B = Rᵀ (−J_p + [u]× J_ω),   P = (I − s sᵀ) / d
//
// with p, R the link's pose and J = [J_p; J_ω] its world-aligned Jacobian (a FrameFeature's). Allocation-free.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mot/common/math.h"

namespace mot::tasks {

struct GazeRows {
  Eigen::Vector3d u = Eigen::Vector3d::Zero(), s = Eigen::Vector3d::UnitX();
  double d = 0.0;
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d Rt = Eigen::Matrix3d::Identity();  ///< Rᵀ, the link's rotation transposed

  /// Fills u, d, Rt, s, P, B (3 x nv) and A = P B. Returns false, with only u and d written, when the target is at
  /// the link origin: the direction is then undefined.
  bool compute(const Eigen::Isometry3d& T, const Eigen::MatrixXd& J, const Eigen::Vector3d& target, Eigen::MatrixXd& B,
               Eigen::Ref<Eigen::MatrixXd> A) {
    u = target - T.translation();
    d = u.norm();
    if (!(d > 1e-9)) return false;
    Rt = T.linear().transpose();
    s = Rt * u / d;
    B.noalias() = (Rt * skew(u)) * J.bottomRows<3>();
    B.noalias() -= Rt * J.topRows<3>();
    P = (Eigen::Matrix3d::Identity() - s * s.transpose()) / d;
    A.noalias() = P * B;
    return true;
  }
};

}  // namespace mot::tasks

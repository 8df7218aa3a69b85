#pragma once
// Small geometric helpers used across MoT (header-only, allocation-free).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>

namespace mot {

/// +∞: an absent bound (lower = −kInf, upper = kInf) everywhere in MoT.
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// [v]×, the matrix of the cross product: skew(v) * w = v × w.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

/// Rotation vector of R: angle in [0, π] times the unit axis.
inline Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Rotation of rotation vector w (angle |w|, axis w/|w|): the inverse of rotationLog.
inline Eigen::Matrix3d rotationExp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace mot

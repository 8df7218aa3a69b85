#pragma once
// Small geometric helpers used across MoT (header-only, allocation-free).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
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

/// The geodesic error on the unit sphere from unit vector s to unit vector a: θ t, θ = the angle between
/// them (rad) and t the unit tangent at s towards a, so that ṡ = λ θ t moves s along the great circle to a.
/// Opposite vectors take any tangent; equal ones give 0. (The gaze tasks' error.)
inline Eigen::Vector3d sphereError(const Eigen::Vector3d& s, const Eigen::Vector3d& a) {
  const double c = std::clamp(a.dot(s), -1.0, 1.0);
  const Eigen::Vector3d t = a - c * s;
  const double tn = t.norm(), theta = std::acos(c);
  if (tn > 1e-12) return theta * t / tn;
  if (c < 0) return theta * s.unitOrthogonal();
  return Eigen::Vector3d::Zero();
}

}  // namespace mot

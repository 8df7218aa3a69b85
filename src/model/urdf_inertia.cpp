#include "urdf_inertia.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace mot::model::detail {

namespace {

constexpr double kMargin = 1e-9;  // relative to the trace

bool moves(const UrdfLink& link) { return link.joint_type != JointType::Fixed; }

// The nearest (Frobenius) tensor with principal moments a, b, c >= kMinInertia and each <= the sum of the
// other two: the moments are projected onto the triangle cone (one violated face at a time, which is the
// exact projection when one face is violated, as with a rod-like or planar part) and floored.
Eigen::Matrix3d boundedInertia(const Eigen::Matrix3d& I) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (I + I.transpose()));
  Eigen::Vector3d m = eig.eigenvalues().cwiseMax(0.0);
  // Strictly inside the cone by kMargin of the trace: a tensor on its boundary (a rod, a flat plate) fails
  // MuJoCo's own test by round-off in its eigen-decomposition.
  const double margin = kMargin * std::max(m.sum(), 3 * kMinInertia);
  for (int pass = 0; pass < 4; ++pass) {
    for (int k = 0; k < 3; ++k) {
      const double excess = m[k] - m[(k + 1) % 3] - m[(k + 2) % 3] + margin;
      if (excess > 0) {
        m[k] -= excess / 3;
        m[(k + 1) % 3] += excess / 3;
        m[(k + 2) % 3] += excess / 3;
      }
    }
    m = m.cwiseMax(kMinInertia);
  }
  return eig.eigenvectors() * m.asDiagonal() * eig.eigenvectors().transpose();
}

Eigen::Vector3d moments(const Eigen::Matrix3d& I) { return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues(); }

// MuJoCo's own tests on the principal moments (ascending), positive and A + B >= C, with the margin its
// round-off needs.
bool physical(const Eigen::Vector3d& m) {
  return m.minCoeff() >= kMinInertia && m[0] + m[1] >= m[2] + 0.5 * kMargin * m.sum();
}

}  // namespace

MergedInertia mergeInertia(const UrdfDescription& urdf, bool floating_base, const std::string& origin) {
  const std::size_t n = urdf.links.size();
  MergedInertia out;
  out.host.assign(n, 0);
  out.body.assign(n, BodyInertia{});
  std::vector<Eigen::Isometry3d> host_T_link(n, Eigen::Isometry3d::Identity());
  // links[] is in depth-first order: a parent comes before its children.
  for (std::size_t i = 0; i < n; ++i) {
    const UrdfLink& link = urdf.links[i];
    if (attachedToWorld(urdf, link) || moves(link)) {
      out.host[i] = static_cast<int>(i);
    } else {
      const auto p = static_cast<std::size_t>(link.parent);
      out.host[i] = out.host[p];
      host_T_link[i] = host_T_link[p] * link.parent_T_joint;
    }
  }
  // Sums per host: mass, first moment, and the second moment about the host origin.
  std::vector<Eigen::Vector3d> first(n, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> second(n, Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const UrdfLink& link = urdf.links[i];
    if (link.mass <= 0) continue;
    const auto h = static_cast<std::size_t>(out.host[i]);
    const Eigen::Matrix3d R = host_T_link[i].linear();
    const Eigen::Vector3d c = host_T_link[i] * link.com;
    out.body[h].mass += link.mass;
    first[h] += link.mass * c;
    second[h] += R * link.inertia * R.transpose() + link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  for (std::size_t h = 0; h < n; ++h) {
    if (out.host[h] != static_cast<int>(h)) continue;
    BodyInertia& b = out.body[h];
    const UrdfLink& link = urdf.links[h];
    if (link.name == "world" && link.parent < 0) continue;  // MuJoCo's world body: no inertial
    if (b.mass > 0) {
      b.com = first[h] / b.mass;
      b.inertia = second[h] - b.mass * (b.com.squaredNorm() * Eigen::Matrix3d::Identity() - b.com * b.com.transpose());
    }
    const bool moving = moves(link) || (attachedToWorld(urdf, link) && floating_base);
    // A static massless body needs no inertial; anything else must be physical.
    if (b.mass <= 0 && !moving) continue;
    const Eigen::Vector3d before = moments(b.inertia);
    if (b.mass >= kMinMass && physical(before)) continue;
    std::ostringstream why;
    why.precision(3);
    why << "URDF " << origin << ": line " << link.line << ": link '" << link.name << "'";
    int merged = 0;
    for (std::size_t i = 0; i < n; ++i) merged += out.host[i] == static_cast<int>(h) && i != h;
    if (merged) why << " (with " << merged << " fixed-joint link" << (merged > 1 ? "s" : "") << " merged)";
    if (b.mass < kMinMass) {
      why << ": mass " << b.mass << " kg raised to " << kMinMass << " kg";
      b.mass = kMinMass;
    }
    if (!physical(before)) {
      b.inertia = boundedInertia(b.inertia);
      const Eigen::Vector3d after = moments(b.inertia);
      why << ": principal inertia (" << before[0] << ", " << before[1] << ", " << before[2]
          << ") kg m² bounded to the nearest valid (" << after[0] << ", " << after[1] << ", " << after[2] << ")";
    }
    out.bounded.push_back(why.str());
  }
  return out;
}

}  // namespace mot::model::detail

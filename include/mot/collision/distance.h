#pragma once
// Distance between two shapes at world poses, with the witness points and the normal.
//
//   d = signed distance (m): > 0 apart, < 0 penetrating (then −d is the penetration depth)
//   point_a, point_b: the closest points (world) on a and on b (when penetrating: the deepest points)
//   normal: unit, from a towards b, so that moving b along it by δ increases d by δ
//
// Spheres and capsules (the fitted robot links) use an exact closed form: the closest points of two segments
// (a sphere is a segment of zero length), then the radii. A sphere or capsule against a box: the box's signed
// distance is convex along the capsule's segment, so a golden-section search finds its minimum to 1e-12 (and
// its point and normal exactly). Planes: the shape's lowest point along the normal. Every other pair (boxes
// with boxes, cylinders) goes through FCL 0.7 (libccd's GJK, stopped at ~2e-4 m; EPA when penetrating), on
// geometry built once per shape (Collider); FCL allocates twice per such query (its libccd shapes), ten times
// for a mesh (a Convex's libccd view; tests/no_alloc pins both). Meshes collide as their convex hull.
#include <memory>
#include <vector>

#include "mot/collision/shape.h"

namespace mot::collision {

struct Proximity {
  double distance = 0;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero(), point_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Closest points of the segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision Detection, 5.1.9).
void closestPointsOfSegments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                             const Eigen::Vector3d& q1, Eigen::Vector3d& on_p, Eigen::Vector3d& on_q);

/// Distance queries between a fixed set of shapes (their FCL geometry built once, in the constructor).
class Collider {
 public:
  explicit Collider(std::vector<Shape> shapes);
  ~Collider();
  Collider(Collider&&) noexcept;
  Collider& operator=(Collider&&) noexcept;

  int size() const { return static_cast<int>(shapes_.size()); }
  const Shape& shape(int i) const { return shapes_[static_cast<std::size_t>(i)]; }
  /// Shapes i and j, each at its world pose (the pose of what carries it, times the shape's own pose).
  Proximity distance(int i, const Eigen::Isometry3d& world_T_i, int j, const Eigen::Isometry3d& world_T_j) const;
  /// Whether the pair (i, j) uses the closed form (spheres and capsules) rather than FCL.
  bool analytic(int i, int j) const;

 private:
  std::vector<Shape> shapes_;
  struct Fcl;
  std::unique_ptr<Fcl> fcl_;
};

}  // namespace mot::collision

#pragma once
// Shape: a collision primitive, as the URDF's <collision> and the YAML's `world:` give them (m).
//
//   Sphere    size = (radius, 0, 0)
//   Capsule   size = (radius, length, 0)   axis = the pose's z, length between the two cap centres
//   Cylinder  size = (radius, length, 0)   axis = the pose's z
//   Box       size = full extents (x, y, z)
//   Plane     the pose's xy-plane, normal = its z (a half-space: everything below is inside)
//   Mesh      `mesh`'s vertices in the pose's frame; collides as their convex hull (mot/collision/mesh.h);
//             size = the extents of its bounding box
//
// The pose is in the frame of what carries the shape: the link's frame for the robot, the world for the
// environment.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "mot/collision/mesh.h"

namespace mot::collision {

struct Shape {
  enum class Type { Sphere, Capsule, Cylinder, Box, Plane, Mesh };
  Type type = Type::Sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string name;  ///< for messages and logs ("" for a robot link's shapes)
  std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh only

  static Shape sphere(double radius, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  static Shape capsule(double radius, double length, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  static Shape box(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  static Shape plane(const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
  /// Throws std::invalid_argument on a null or empty mesh.
  static Shape convexMesh(std::shared_ptr<const TriangleMesh> mesh, const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());
};

/// "sphere", "capsule", ...
const char* toString(Shape::Type type);

}  // namespace mot::collision

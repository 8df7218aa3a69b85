#include "mot/collision/shape.h"

#include <stdexcept>

namespace mot::collision {

Shape Shape::sphere(double radius, const Eigen::Isometry3d& pose) { return {Type::Sphere, {radius, 0, 0}, pose, "", nullptr}; }
Shape Shape::capsule(double radius, double length, const Eigen::Isometry3d& pose) {
  return {Type::Capsule, {radius, length, 0}, pose, "", nullptr};
}
Shape Shape::box(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) { return {Type::Box, size, pose, "", nullptr}; }
Shape Shape::plane(const Eigen::Isometry3d& pose) { return {Type::Plane, Eigen::Vector3d::Zero(), pose, "", nullptr}; }
Shape Shape::convexMesh(std::shared_ptr<const TriangleMesh> mesh, const Eigen::Isometry3d& pose) {
  if (!mesh || mesh->vertices.empty()) throw std::invalid_argument("collision: a mesh shape needs vertices");
  Eigen::Vector3d lo = mesh->vertices.front(), hi = lo;
  for (const auto& v : mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  Shape s{Type::Mesh, hi - lo, pose, "", nullptr};
  s.mesh = std::move(mesh);
  return s;
}

const char* toString(Shape::Type type) {
  switch (type) {
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Capsule: return "capsule";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Box: return "box";
    case Shape::Type::Plane: return "plane";
    case Shape::Type::Mesh: return "mesh";
  }
  return "?";
}

}  // namespace mot::collision

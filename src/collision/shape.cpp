#include "mot/collision/shape.h"

namespace mot::collision {

Shape Shape::sphere(double radius, const Eigen::Isometry3d& pose) { return {Type::Sphere, {radius, 0, 0}, pose, ""}; }
Shape Shape::capsule(double radius, double length, const Eigen::Isometry3d& pose) {
  return {Type::Capsule, {radius, length, 0}, pose, ""};
}
Shape Shape::box(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) { return {Type::Box, size, pose, ""}; }
Shape Shape::plane(const Eigen::Isometry3d& pose) { return {Type::Plane, Eigen::Vector3d::Zero(), pose, ""}; }

const char* toString(Shape::Type type) {
  switch (type) {
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Capsule: return "capsule";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Box: return "box";
    case Shape::Type::Plane: return "plane";
  }
  return "?";
}

}  // namespace mot::collision

#pragma once
// CollisionAvoidance: the robot's links keep at least d_s from the environment's shapes (CollisionDamper's
// velocity damper, for link/obstacle pairs).
//
// Obstacles: world-posed shapes (mot/collision/shape.h), the same objects `mot sim` puts in its scene (the
// YAML `world:` boxes and planes; the ground is left out: the feet stand on it). Links: those given (each must
// have shapes in the geometry), or every link with shapes.
#include "mot/collision/robot_geometry.h"
#include "mot/constraints/velocity/collision_damper.h"

namespace mot::constraints::velocity {

class CollisionAvoidance : public CollisionDamper {
 public:
  using Ptr = std::shared_ptr<CollisionAvoidance>;

  CollisionAvoidance(model::ModelRef model, const collision::RobotGeometry& geometry,
                     std::vector<collision::Shape> obstacles, const DamperOptions& options = {},
                     const std::vector<std::string>& links = {}, std::string name = "collision_avoidance");

 private:
  static Setup build(const std::string& name, const model::ModelInterface& model, const collision::RobotGeometry& geometry,
                     std::vector<collision::Shape> obstacles, const DamperOptions& options, const std::vector<std::string>& links);
};

}  // namespace mot::constraints::velocity

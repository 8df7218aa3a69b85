#pragma once
// SelfCollision: the robot's links keep at least d_s apart (CollisionDamper's velocity damper, for link pairs).
//
// Geometry: mot/collision/robot_geometry.h (URDF primitives, capsules fitted elsewhere). Pairs: the geometry's
// selfCollisionPairs(model.srdf()) (every two non-adjacent bodies, minus the SRDF's disable_collisions), or
// the list given. Pairs already closer than d_s when the constraint is built (links that touch by design at
// the starting posture) are dropped, and listed by droppedPairs(): the damper would otherwise push them
// apart forever.
#include "mot/collision/robot_geometry.h"
#include "mot/constraints/velocity/collision_damper.h"

namespace mot::constraints::velocity {

class SelfCollision : public CollisionDamper {
 public:
  using Ptr = std::shared_ptr<SelfCollision>;

  /// The model must be updated (its current state decides droppedPairs()). `link_pairs` index
  /// geometry.links(); empty: geometry.selfCollisionPairs(model.srdf()).
  SelfCollision(std::string name, const model::ModelInterface& model, const collision::RobotGeometry& geometry,
                const DamperOptions& options = {}, std::vector<std::pair<int, int>> link_pairs = {});
  /// "LForearm/Waist": link pairs left out because they were closer than d_s at construction.
  const std::vector<std::string>& droppedPairs() const { return dropped_pairs_; }
  /// Link pairs kept (each has one row candidate per pair of their shapes).
  int linkPairs() const { return link_pairs_; }

 private:
  struct Built {
    Setup setup;
    std::vector<std::string> dropped;
    int link_pairs = 0;
  };
  static Built build(const std::string& name, const model::ModelInterface& model, const collision::RobotGeometry& geometry,
                     const DamperOptions& options, std::vector<std::pair<int, int>> link_pairs);
  SelfCollision(std::string name, const model::ModelInterface& model, Built built, const DamperOptions& options);

  std::vector<std::string> dropped_pairs_;
  int link_pairs_ = 0;
};

}  // namespace mot::constraints::velocity

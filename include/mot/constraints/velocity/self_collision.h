#pragma once
// SelfCollision: the robot's links keep at least d_s apart (CollisionDamper's velocity damper, for link pairs).
//
// Geometry: mot/collision/robot_geometry.h (URDF primitives, capsules fitted elsewhere). Pairs: the geometry's
// selfCollisionPairs(model.srdf()) (every two non-adjacent bodies, minus the SRDF's disable_collisions), or
// the list given. Pairs already closer than d_s when the constraint is built (links that touch by design at
// the starting posture) are dropped, and listed by droppedPairs() with their distance: the damper would
// otherwise push them apart forever. Dropping is never silent: more than kDroppedPairsWarning of the
// candidate pairs dropped warns (mot::warn, naming the constraint and the count), and mot solve/run/sim
// report every dropped pair. `keep` names pairs kept even when closer (their rows then push them apart).
#include "mot/collision/robot_geometry.h"
#include "mot/constraints/velocity/collision_damper.h"

namespace mot::constraints::velocity {

/// The fraction of candidate pairs whose dropping warns: a geometry that mostly overlaps (a mesh read in the
/// wrong units, hulls far larger than the links) would otherwise leave the constraint nearly empty.
inline constexpr double kDroppedPairsWarning = 0.25;

/// A link pair left out at construction: "LForearm/Waist" and its distance then (m, < d_s; negative: they
/// overlap).
struct DroppedPair {
  std::string links;
  double distance = 0.0;
};

class SelfCollision : public CollisionDamper {
 public:
  using Ptr = std::shared_ptr<SelfCollision>;

  /// The model must be updated (its current state decides droppedPairs()). `link_pairs` index
  /// geometry.links(); empty: geometry.selfCollisionPairs(model.srdf()). `keep`: pairs (indices as
  /// link_pairs) kept even when closer than d_s; `keep_all` keeps every pair.
  SelfCollision(model::ModelRef model, const collision::RobotGeometry& geometry, const DamperOptions& options = {},
                std::vector<std::pair<int, int>> link_pairs = {}, std::vector<std::pair<int, int>> keep = {},
                bool keep_all = false, std::string name = "self_collision");
  /// The link pairs left out because they were closer than d_s at construction.
  const std::vector<DroppedPair>& droppedPairs() const { return dropped_pairs_; }
  /// Link pairs considered (kept + dropped).
  int candidatePairs() const { return link_pairs_ + static_cast<int>(dropped_pairs_.size()); }
  /// Link pairs kept (each has one row candidate per pair of their shapes).
  int linkPairs() const { return link_pairs_; }

 private:
  struct Built {
    Setup setup;
    std::vector<DroppedPair> dropped;
    int link_pairs = 0;
  };
  static Built build(const std::string& name, const model::ModelInterface& model, const collision::RobotGeometry& geometry,
                     const DamperOptions& options, std::vector<std::pair<int, int>> link_pairs,
                     const std::vector<std::pair<int, int>>& keep, bool keep_all);
  SelfCollision(std::string name, model::ModelRef model, Built built, const DamperOptions& options);

  std::vector<DroppedPair> dropped_pairs_;
  int link_pairs_ = 0;
};

}  // namespace mot::constraints::velocity

#pragma once
// RobotGeometry: what each link of a robot occupies, and which pairs of links may collide.
//
// A link's shapes are its URDF <collision> primitives (box, cylinder, sphere, capsule) and meshes (.stl, .obj,
// .dae, as their convex hulls: mot/collision/mesh.h) whose files exist; meshes whose files are absent are
// skipped and counted (the shared models ship none). A link without any shape is fitted: a capsule along each segment from the link's origin (its joint) to a
// child's joint, of radius
//     r = clamp(√(m / (ρ π L)), r_min, r_max)      m the link's mass, L the segment, ρ = 1000 kg/m³
// (the mass spread as a water-dense cylinder), or the radius given for that link; a leaf with mass but no
// child gets a sphere of its mass at its centre of mass. Links attached by fixed joints are one body; a body with
// primitives on any of its links (a foot's box) gets no fitted shapes on its other links (its sole frame).
//
// Self-collision pairs: every two bodies with shapes, minus those adjacent in the tree (a joint between
// them), minus the SRDF's <disable_collisions> (by link name, applied to the links' bodies). An explicit
// list replaces that rule.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mot/collision/shape.h"
#include "mot/model/model_interface.h"

namespace mot::collision {

struct FitOptions {
  std::map<std::string, double> radius;  ///< per link (m), for its fitted capsules
  double r_min = 0.012, r_max = 0.045;   ///< m, the default radius's range
  double density = 1000.0;               ///< kg/m³
};

struct LinkGeometry {
  std::string link;  ///< the URDF link that carries the shapes (a body's links share one entry each)
  int link_id = -1;  ///< the model's link id
  int body = -1;     ///< index of the rigid body (links joined by fixed joints share one)
  std::string joint;  ///< the URDF joint from its parent link ("" at the root)
  std::vector<Shape> shapes;  ///< in the link's frame
  bool fitted = false;        ///< the shapes were fitted (no URDF primitives)
};

class RobotGeometry {
 public:
  /// Reads `urdf_path` (the model's own file) for the primitives, the tree and the masses. Throws on unknown
  /// links in `options.radius` (with suggestions) and on negative radii. An MJCF file (.xml; the model must
  /// be the MuJoCo backend's, loaded from it): each body's colliding geoms (contype or conaffinity set) as
  /// MuJoCo compiled them, meshes as their vertices; nothing is fitted.
  RobotGeometry(const model::ModelInterface& model, const std::string& urdf_path, const FitOptions& options = {});

  const std::vector<LinkGeometry>& links() const { return links_; }
  /// The entry of a link (throws, with suggestions, when it has none).
  const LinkGeometry& link(const std::string& name) const;
  int meshesSkipped() const { return meshes_skipped_; }
  int meshesLoaded() const { return meshes_loaded_; }

  /// Link pairs (indices into links()) that may collide: see the header. Both orders never appear.
  std::vector<std::pair<int, int>> selfCollisionPairs(const model::Srdf& srdf) const;
  /// The same from an explicit list of link names (each must have shapes; throws naming an unknown one).
  std::vector<std::pair<int, int>> pairsOf(const std::vector<std::pair<std::string, std::string>>& names) const;

 private:
  void fromMjcf(const model::ModelInterface& model, const std::string& path);

  std::vector<LinkGeometry> links_;
  std::vector<int> body_parent_;          // per body: the body its root joint hangs from (−1 at the root)
  std::map<std::string, int> link_body_;  // every URDF link's body
  int meshes_skipped_ = 0, meshes_loaded_ = 0;
};

}  // namespace mot::collision

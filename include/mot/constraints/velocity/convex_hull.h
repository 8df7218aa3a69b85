#pragma once
// ConvexHull: the CoM's ground projection inside the support polygon. The founding paper calls it
// StaticStability: that name is accepted too (the alias below, YAML `type: StaticStability`, Python
// mot.constraints.velocity.StaticStability); ConvexHull stays the primary name, because it says what the
// rows are (static balance is their purpose only on flat ground and slow motion).
//
//   polygon: the 2-D convex hull (x, y, world frame) of the contact points — each contact link's origin, or
//            given points on the links — with each edge moved inwards by a margin (m);
//   edge k (counter-clockwise, outward unit normal n_k, a point p_k on it):  n_kᵀ c_xy ≤ n_kᵀ p_k − margin
//   as a velocity constraint (first order, dt in s, 0 < γ ≤ 1):
//            n_kᵀ J_com,xy v ≤ γ (n_kᵀ p_k − margin − n_kᵀ c_xy)/dt
//
// The hull is recomputed every update (contacts move); there are as many rows as contact points (the most
// edges a hull of them can have), unused rows are left unbounded. Needs ≥ 3 non-collinear points, else all
// rows are unbounded.
#include <string>
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class ConvexHull : public Constraint {
 public:
  using Ptr = std::shared_ptr<ConvexHull>;

  /// Contact points: the origins of `links`.
  ConvexHull(model::ModelRef model, const std::vector<std::string>& links, double dt,
             double margin = 0.0, double gain = 1.0, std::string name = "convex_hull");
  /// Contact points: `points[i]` (link frame of `links[i]`, m).
  ConvexHull(model::ModelRef model, const std::vector<std::string>& links,
             const std::vector<Eigen::Vector3d>& points, double dt, double margin = 0.0, double gain = 1.0,
             std::string name = "convex_hull");

  /// Hull vertices (x, y, world), counter-clockwise, at the last update (first hullSize() entries).
  const std::vector<Eigen::Vector2d>& hull() const { return hull_; }
  int hullSize() const { return hull_size_; }
  void setMargin(double margin) { margin_ = margin; }

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  std::vector<int> links_;
  std::vector<Eigen::Vector3d> points_;
  double dt_, margin_, gain_;
  std::vector<Eigen::Vector2d> xy_, hull_;
  int hull_size_ = 0;
  Eigen::MatrixXd Jcom_;
};

/// The founding paper's name (its Fig. 3).
using StaticStability = ConvexHull;

}  // namespace mot::constraints::velocity

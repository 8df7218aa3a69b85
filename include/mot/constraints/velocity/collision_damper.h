#pragma once
// CollisionDamper: the velocity damper of Faverjon & Tournassoud, for pairs of shapes (the base of
// SelfCollision and CollisionAvoidance).
//
//     ḋ ≥ −ξ (d − d_s) / (d_i − d_s)      for each pair closer than the influence distance d_i
//     ḋ = nᵀ (J_b(p_b) − J_a(p_a)) v       one row per pair          (m/s)
//
// d: the pair's signed distance (mot/collision/distance.h), p_a and p_b its witness points, n the unit normal
// from a to b, J_x(p) the world-aligned Jacobian of point p on x's link (0 for the environment). With d = d_s
// the bound is ḋ ≥ 0: the pair can stop, never come closer; between d_s and d_i it may approach at most at
// ξ (d − d_s)/(d_i − d_s) m/s, so d decays to d_s exponentially (rate ξ/(d_i − d_s)) and never below it in
// continuous time. Below d_s (or penetrating), the bound is positive: it pushes the pair apart.
//
// Options: d_s (m, ≥ 0), d_i (m, > d_s), ξ (m/s, > 0), max_rows. A pair is two shapes (a link pair gives
// one per pair of their shapes: each is constrained, since the closest of them changes as the links move).
// The constraint has max_rows rows, the closest pairs within d_i each cycle (the other rows: 0 ≤ ∞);
// droppedRows() counts the pairs within d_i left without a row. Pairs beyond d_i + the sum of the two
// shapes' bounding radii are culled without a distance query. Nothing allocates in update().
//
// Yielding (setWithin, YAML `within: [AccelerationLimits]`): a hard acceleration box |v − v_prev| ≤ a·dt
// cannot always turn an approach as fast as the damper asks (a pair entering d_i faster than ξ). Given the
// boxes (bound constraints on v) it must live with, each row's bound is lowered, where needed, to the most the
// boxes let that row reach (max over the box of the row · v), so that no row alone contradicts them; the
// approach is then braked as hard as the boxes allow. yielded() counts the rows lowered. This does not make
// several rows jointly compatible with the box: on examples/reach_across.yaml with a = 20 rad/s², 230 of 4001
// cycles stay Infeasible with or without it (48 with a = 50, the example's value), and get the stack's safe
// fallback. (Lowering every row to admit the box's point nearest zero would make every cycle feasible, but
// it weakened the damper until the hand went 3.6 cm into the trunk: not done.)
//
// After update(): minimumDistance() and the pair that has it, withinInfluence(), penetrating() (pairs with
// d < 0: a named state, reported by `mot run` as <name>_distance < 0). An inactive damper still measures.
#include <string>
#include <vector>

#include "mot/collision/distance.h"
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

struct DamperOptions {
  double d_s = 0.02;   ///< m, the safety distance
  double d_i = 0.10;   ///< m, the influence distance
  double xi = 0.20;    ///< m/s, the approach speed at d_i
  int max_rows = 32;   ///< rows: the closest pairs within d_i
};

class CollisionDamper : public Constraint {
 public:
  using Ptr = std::shared_ptr<CollisionDamper>;

  const DamperOptions& options() const { return options_; }
  int pairs() const { return static_cast<int>(pairs_.size()); }
  /// "LForearm/Waist", "l_wrist/table".
  std::string pairName(int pair) const;
  /// "<name>[<the pair behind the row at the last update>]": "self_collision[LForearm/Waist]"; a row no
  /// pair uses this cycle is "<name>[<row>: unused]".
  std::string rowName(int row) const override;
  /// A row's subject is its pair's links (the shape pairs of one link pair are one subject; −1 unused),
  /// named "<name>[LForearm/Waist]".
  int rowSubject(int row) const override {
    const int pair = rowPair(row);
    return pair < 0 ? -1 : subject_of_pair_[static_cast<std::size_t>(pair)];
  }
  int rowSubjects() const override { return static_cast<int>(subject_names_.size()); }
  std::string subjectName(int subject) const override;
  /// The last update's smallest distance (m; +∞ when every pair was culled beyond d_i) and its pair (−1).
  double minimumDistance() const { return min_distance_; }
  /// Introspection (Constraint): logs minimumDistance() (m; < 0 penetrating).
  std::vector<std::string> signalNames() const override { return {"distance"}; }
  void signals(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd> out) const override {
    out[0] = min_distance_;
  }
  int closestPair() const { return closest_; }
  /// Pairs within d_i at the last update.
  int withinInfluence() const { return within_count_; }
  int penetrating() const { return penetrating_; }
  /// The last update's result for a pair (valid when it was within its culling distance).
  const collision::Proximity& proximity(int pair) const { return proximity_[static_cast<std::size_t>(pair)]; }
  /// Bound constraints (AccelerationLimits, ...) the rows yield to; they become children (updated first).
  /// Throws on one without bounds or of another size.
  void setWithin(std::vector<Constraint::Ptr> within);
  const std::vector<Constraint::Ptr>& childConstraints() const override { return within_; }
  /// Rows whose bound was lowered to what the `within` boxes reach, at the last update.
  int yielded() const { return yielded_; }
  /// Whether the pair's distance is the closed form (spheres, capsules, planes) or FCL's (to ~2e-4 m).
  bool analytic(int pair) const;
  /// The pair behind row r at the last update (rows hold the closest pairs, closest first), −1 if unused.
  int rowPair(int row) const { return row < used_ ? order_[static_cast<std::size_t>(row)] : -1; }
  /// The damper's row count per cycle versus the pairs within d_i: more would be needed (rows dropped).
  int droppedRows() const { return dropped_; }

 protected:
  struct Pair {
    int a, b;            // shape indices in the collider
    int link_a, link_b;  // model link ids; −1: the world
    std::string name;
  };
  /// What a damper works on: the shapes, each shape's link, and the pairs.
  struct Setup {
    collision::Collider collider;
    std::vector<int> shape_link;  // per shape: its model link id, −1 for an obstacle (its pose is the world's)
    std::vector<Pair> pairs;
  };
  CollisionDamper(std::string name, model::ModelRef model, Setup setup, const DamperOptions& options);
  void computeConstraint() override;
  void whileInactive() override { measure(); }  // inactive (YAML active: false), it still reports distances

  const model::ModelInterface& model_;

 private:
  void poseOf(int shape, Eigen::Isometry3d& T) const;
  void measure();  // the distances, and the closest pairs within d_i in order_[0, used_)
  /// A_row += directionᵀ (the world velocity Jacobian of `point` on `link`), from the link's cached Jacobian.
  void addPointRow(int row, int link, const Eigen::Isometry3d& link_pose, const Eigen::Vector3d& point,
                   const Eigen::Vector3d& direction);

  collision::Collider collider_;
  std::vector<int> shape_link_;        // per shape: its link (−1: world)
  std::vector<double> bounding_;       // per shape: radius of a sphere around it, about its pose's origin
  std::vector<Pair> pairs_;
  std::vector<int> subject_of_pair_;         // per pair: its link pair's index in subject_names_
  std::vector<std::string> subject_names_;   // the distinct pair names
  DamperOptions options_;
  std::vector<collision::Proximity> proximity_;
  std::vector<double> distance_;       // per pair, +∞ if culled
  std::vector<int> order_;             // candidate pairs, sorted by distance
  // Per shape, this cycle: its carrier's pose and its bounding sphere's centre (world). Per distinct link (slot):
  // its origin Jacobian, computed at most once a cycle; a point's row is then nᵀJ_v + (r × n)ᵀJ_ω.
  std::vector<Eigen::Isometry3d> link_pose_;
  std::vector<Eigen::Vector3d> centre_;
  std::vector<int> slot_of_link_, slot_cycle_;  // per model link: its slot (−1: none); per slot: cycle computed
  std::vector<Eigen::MatrixXd> slot_J_;         // per slot: 6 x nv
  int cycle_ = 0;
  double min_distance_ = 0;
  int closest_ = -1, within_count_ = 0, penetrating_ = 0, dropped_ = 0, used_ = 0, yielded_ = 0;
  std::vector<Constraint::Ptr> within_;
  Eigen::VectorXd box_lo_, box_hi_;  // the within boxes' intersection, this cycle
};

void checkDamperOptions(const DamperOptions& options, const std::string& who);

}  // namespace mot::constraints::velocity

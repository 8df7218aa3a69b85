#include "mot/constraints/velocity/collision_damper.h"

#include <algorithm>
#include <unordered_map>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints::velocity {

namespace {
// Radius of a sphere about the shape's own origin that contains it.
double boundingRadius(const collision::Shape& s) {
  using T = collision::Shape::Type;
  switch (s.type) {
    case T::Sphere: return s.size[0];
    case T::Capsule: return s.size[0] + 0.5 * s.size[1];
    case T::Cylinder: return std::hypot(s.size[0], 0.5 * s.size[1]);
    case T::Box: return 0.5 * s.size.norm();
    case T::Plane: return kInf;
    case T::Mesh: {
      double r = 0.0;
      for (const auto& v : s.mesh->vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return kInf;
}

}  // namespace

void checkDamperOptions(const DamperOptions& o, const std::string& who) {
  if (!(o.d_s >= 0) || !std::isfinite(o.d_s)) throw std::invalid_argument(who + ": d_s must be >= 0 (m), got " + std::to_string(o.d_s));
  if (!(o.d_i > o.d_s) || !std::isfinite(o.d_i))
    throw std::invalid_argument(who + ": d_i must be > d_s (m), got d_i = " + std::to_string(o.d_i) + ", d_s = " + std::to_string(o.d_s));
  if (!(o.xi > 0) || !std::isfinite(o.xi)) throw std::invalid_argument(who + ": xi must be > 0 (m/s), got " + std::to_string(o.xi));
  if (o.max_rows < 1) throw std::invalid_argument(who + ": max_rows must be >= 1");
}

CollisionDamper::CollisionDamper(std::string name, model::ModelRef model, Setup setup, const DamperOptions& options)
    : Constraint(std::move(name), model->nv(), std::max(options.max_rows, 1), false),
      model_(model),
      collider_(std::move(setup.collider)),
      shape_link_(std::move(setup.shape_link)),
      pairs_(std::move(setup.pairs)),
      options_(options) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  checkDamperOptions(options, "collision constraint '" + this->name() + "'");
  for (int s = 0; s < collider_.size(); ++s) bounding_.push_back(boundingRadius(collider_.shape(s)));
  std::unordered_map<std::string, int> subject_of_name;
  for (const Pair& p : pairs_) {
    const auto [it, added] = subject_of_name.try_emplace(p.name, static_cast<int>(subject_names_.size()));
    if (added) subject_names_.push_back(p.name);
    subject_of_pair_.push_back(it->second);
  }
  proximity_.resize(pairs_.size());
  distance_.assign(pairs_.size(), kInf);
  order_.assign(pairs_.size(), 0);
  link_pose_.resize(static_cast<std::size_t>(collider_.size()));
  centre_.resize(static_cast<std::size_t>(collider_.size()));
  slot_of_link_.assign(model->linkNames().size(), -1);
  for (const int link : shape_link_)
    if (link >= 0 && slot_of_link_[static_cast<std::size_t>(link)] < 0) {
      slot_of_link_[static_cast<std::size_t>(link)] = static_cast<int>(slot_J_.size());
      slot_J_.push_back(Eigen::MatrixXd::Zero(6, model->nv()));
      slot_cycle_.push_back(-1);
    }
  box_lo_.setZero(model->nv());
  box_hi_.setZero(model->nv());

}

void CollisionDamper::setWithin(std::vector<Constraint::Ptr> within) {
  for (const auto& c : within)
    if (!c || !c->hasBounds() || c->n() != n())
      throw std::invalid_argument("collision constraint '" + name() + "': what it yields to must be bounds on v (" +
                                  (c ? "'" + c->name() + "' is not" : "null") + ")");
  within_ = std::move(within);
}

bool CollisionDamper::analytic(int pair) const {
  const Pair& p = pairs_.at(static_cast<std::size_t>(pair));
  return collider_.analytic(p.a, p.b);
}

std::string CollisionDamper::pairName(int pair) const { return pairs_.at(static_cast<std::size_t>(pair)).name; }

std::string CollisionDamper::subjectName(int subject) const {
  return name() + "[" + subject_names_.at(static_cast<std::size_t>(subject)) + "]";
}

std::string CollisionDamper::rowName(int row) const {
  if (row < 0 || row >= rows()) return Constraint::rowName(row);
  const int pair = rowPair(row);
  return name() + "[" + (pair >= 0 ? pairName(pair) : std::to_string(row) + ": unused") + "]";
}

void CollisionDamper::poseOf(int shape, Eigen::Isometry3d& T) const {
  const int link = shape_link_[static_cast<std::size_t>(shape)];
  if (link < 0) T.setIdentity();  // an obstacle: its shape's pose is already in the world
  else model_.getPose(link, T);
}

void CollisionDamper::addPointRow(int row, int link, const Eigen::Isometry3d& link_pose, const Eigen::Vector3d& point,
                                  const Eigen::Vector3d& direction) {
  const auto slot = static_cast<std::size_t>(slot_of_link_[static_cast<std::size_t>(link)]);
  if (slot_cycle_[slot] != cycle_) {
    model_.getJacobian(link, slot_J_[slot]);
    slot_cycle_[slot] = cycle_;
  }
  const Eigen::MatrixXd& J = slot_J_[slot];
  // The point's velocity is v_o + ω × r (r from the link's origin): nᵀ(ω × r) = (r × n)ᵀ ω.
  const Eigen::Vector3d r_x_n = (point - link_pose.translation()).cross(direction);
  A_.row(row).noalias() += direction.transpose() * J.topRows<3>();
  A_.row(row).noalias() += r_x_n.transpose() * J.bottomRows<3>();
}

void CollisionDamper::measure() {
  ++cycle_;
  for (int s = 0; s < collider_.size(); ++s) {
    const auto i = static_cast<std::size_t>(s);
    const int link = shape_link_[i];
    if (s > 0 && link >= 0 && link == shape_link_[i - 1]) link_pose_[i] = link_pose_[i - 1];  // a link's shapes are consecutive
    else poseOf(s, link_pose_[i]);
    centre_[i] = link_pose_[i] * collider_.shape(s).pose.translation();
  }
  const double d_i = options_.d_i;
  int candidates = 0;
  min_distance_ = kInf;
  closest_ = -1;
  penetrating_ = 0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const Pair& p = pairs_[k];
    const Eigen::Isometry3d &Ta = link_pose_[static_cast<std::size_t>(p.a)], &Tb = link_pose_[static_cast<std::size_t>(p.b)];
    const double ra = bounding_[static_cast<std::size_t>(p.a)], rb = bounding_[static_cast<std::size_t>(p.b)];
    if (std::isfinite(ra) && std::isfinite(rb)) {
      const double reach = d_i + ra + rb;
      if ((centre_[static_cast<std::size_t>(p.b)] - centre_[static_cast<std::size_t>(p.a)]).squaredNorm() > reach * reach) {
        // culled: certainly beyond the influence distance
        distance_[k] = kInf;
        continue;
      }
    }
    proximity_[k] = collider_.distance(p.a, Ta, p.b, Tb);
    const double d = proximity_[k].distance;
    distance_[k] = d;
    if (d < min_distance_) {
      min_distance_ = d;
      closest_ = static_cast<int>(k);
    }
    if (d < 0) ++penetrating_;
    if (d < d_i) order_[static_cast<std::size_t>(candidates++)] = static_cast<int>(k);
  }
  within_count_ = candidates;
  const int used = std::min(candidates, rows());
  dropped_ = candidates - used;
  used_ = used;
  std::partial_sort(order_.begin(), order_.begin() + used, order_.begin() + candidates,
                    [this](int x, int y) { return distance_[static_cast<std::size_t>(x)] < distance_[static_cast<std::size_t>(y)]; });
}

void CollisionDamper::computeConstraint() {
  measure();
  const int used = used_;
  const double scale = options_.xi / (options_.d_i - options_.d_s);
  yielded_ = 0;
  if (!within_.empty()) {
    box_lo_.setConstant(-kInf);
    box_hi_.setConstant(kInf);
    for (const auto& c : within_) {
      box_lo_ = box_lo_.cwiseMax(c->lowerBound());
      box_hi_ = box_hi_.cwiseMin(c->upperBound());
    }
  }
  for (int r = 0; r < rows(); ++r) {
    if (r >= used) {
      A_.row(r).setZero();
      lA_[r] = -kInf;
      uA_[r] = kInf;
      continue;
    }
    const auto k = static_cast<std::size_t>(order_[static_cast<std::size_t>(r)]);
    const Pair& p = pairs_[k];
    const collision::Proximity& x = proximity_[k];
    // ḋ = nᵀ (ṗ_b − ṗ_a), each witness point's velocity from its link's point Jacobian (world-aligned).
    A_.row(r).setZero();
    if (p.link_a >= 0) addPointRow(r, p.link_a, link_pose_[static_cast<std::size_t>(p.a)], x.point_a, -x.normal);
    if (p.link_b >= 0) addPointRow(r, p.link_b, link_pose_[static_cast<std::size_t>(p.b)], x.point_b, x.normal);
    lA_[r] = -scale * (x.distance - options_.d_s);
    uA_[r] = kInf;
    if (!within_.empty()) {  // no more than the boxes let this row reach: max over l ≤ v ≤ u of A_r v
      double reach = 0;
      for (Eigen::Index j = 0; j < A_.cols(); ++j) {
        const double a = A_(r, j);
        if (a != 0) reach += a > 0 ? a * box_hi_[j] : a * box_lo_[j];
      }
      if (reach < lA_[r]) {
        lA_[r] = reach - 1e-9 * (1 + std::abs(reach));  // just inside: the QP meets rows to ~1e-9
        ++yielded_;
      }
    }
  }
}

}  // namespace mot::constraints::velocity

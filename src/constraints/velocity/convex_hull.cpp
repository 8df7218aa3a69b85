#include "mot/constraints/velocity/convex_hull.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints::velocity {
namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

ConvexHull::ConvexHull(model::ModelRef model, const std::vector<std::string>& links, double dt,
                       double margin, double gain, std::string name)
    : ConvexHull(model, links, std::vector<Eigen::Vector3d>(links.size(), Eigen::Vector3d::Zero()), dt, margin, gain,
                 std::move(name)) {}

ConvexHull::ConvexHull(model::ModelRef model, const std::vector<std::string>& links,
                       const std::vector<Eigen::Vector3d>& points, double dt, double margin, double gain, std::string name)
    : Constraint(std::move(name), model->nv(), static_cast<int>(links.size()), false),
      model_(model),
      points_(points),
      dt_(dt),
      margin_(margin),
      gain_(gain) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  if (links.size() != points.size())
    throw std::invalid_argument("ConvexHull '" + this->name() + "': one point per link");
  if (links.size() < 3) throw std::invalid_argument("ConvexHull '" + this->name() + "': needs at least 3 contact points");
  if (!(dt > 0.0) || !(gain > 0.0 && gain <= 1.0))
    throw std::invalid_argument("ConvexHull '" + this->name() + "': needs dt > 0 and gain in (0, 1]");
  for (const auto& l : links) links_.push_back(model->linkId(l));
  xy_.resize(links.size());
  hull_.resize(2 * links.size());
  Jcom_.setZero(3, model->nv());
}

void ConvexHull::computeConstraint() {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    Eigen::Isometry3d T;
    model_.getPose(links_[i], T);
    xy_[i] = (T * points_[i]).head<2>();
  }
  // Andrew's monotone chain, counter-clockwise, collinear points dropped. In place: no allocation.
  std::sort(xy_.begin(), xy_.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const int m = static_cast<int>(xy_.size());
  int k = 0;
  for (int i = 0; i < m; ++i) {
    while (k >= 2 && cross(hull_[k - 2], hull_[k - 1], xy_[i]) <= 0) --k;
    hull_[k++] = xy_[i];
  }
  for (int i = m - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(hull_[k - 2], hull_[k - 1], xy_[i]) <= 0) --k;
    hull_[k++] = xy_[i];
  }
  hull_size_ = std::max(0, k - 1);  // the last point repeats the first

  model_.getCOMJacobian(Jcom_);
  Eigen::Vector3d c;
  model_.getCOM(c);
  A_.setZero();
  lA_.setConstant(-kInf);
  uA_.setConstant(kInf);
  if (hull_size_ < 3) return;
  const double scale = gain_ / dt_;
  for (int e = 0; e < hull_size_; ++e) {
    const Eigen::Vector2d& p0 = hull_[e];
    const Eigen::Vector2d& p1 = hull_[(e + 1) % hull_size_];
    const Eigen::Vector2d dir = p1 - p0;
    const double len = dir.norm();
    if (!(len > 1e-12)) continue;
    const Eigen::Vector2d normal(dir.y() / len, -dir.x() / len);  // outward for a counter-clockwise polygon
    A_.row(e).noalias() = normal.transpose() * Jcom_.topRows<2>();
    uA_[e] = scale * (normal.dot(p0) - margin_ - normal.dot(c.head<2>()));
  }
}

}  // namespace mot::constraints::velocity

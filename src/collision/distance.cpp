#include "mot/collision/distance.h"

#include <algorithm>
#include <cmath>
#include <fcl/narrowphase/distance.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <stdexcept>

namespace mot::collision {

namespace {

bool isRound(const Shape& s) { return s.type == Shape::Type::Sphere || s.type == Shape::Type::Capsule; }

// The core segment of a sphere (a point) or a capsule (its axis between the cap centres), in the world.
void segment(const Shape& s, const Eigen::Isometry3d& T, Eigen::Vector3d& p0, Eigen::Vector3d& p1) {
  const Eigen::Vector3d c = T.translation();
  if (s.type == Shape::Type::Sphere) {
    p0 = p1 = c;
    return;
  }
  const Eigen::Vector3d half = 0.5 * s.size[1] * T.linear().col(2);
  p0 = c - half;
  p1 = c + half;
}

// The point of s deepest along −n (its support point in that direction), in the world.
Eigen::Vector3d lowestPoint(const Shape& s, const Eigen::Isometry3d& T, const Eigen::Vector3d& n) {
  const Eigen::Vector3d c = T.translation();
  const Eigen::Matrix3d& R = T.linear();
  switch (s.type) {
    case Shape::Type::Sphere: return c - s.size[0] * n;
    case Shape::Type::Capsule: {
      const Eigen::Vector3d half = 0.5 * s.size[1] * R.col(2);
      return Eigen::Vector3d(n.dot(half) > 0 ? Eigen::Vector3d(c - half) : Eigen::Vector3d(c + half)) - s.size[0] * n;
    }
    case Shape::Type::Cylinder: {
      const Eigen::Vector3d axis = R.col(2), half = 0.5 * s.size[1] * axis;
      Eigen::Vector3d radial = n - n.dot(axis) * axis;
      const double norm = radial.norm();
      radial = norm > 1e-12 ? Eigen::Vector3d(radial / norm) : Eigen::Vector3d::Zero();
      return Eigen::Vector3d(n.dot(half) > 0 ? Eigen::Vector3d(c - half) : Eigen::Vector3d(c + half)) - s.size[0] * radial;
    }
    case Shape::Type::Box: {
      Eigen::Vector3d p = c;
      for (int k = 0; k < 3; ++k) p -= (n.dot(R.col(k)) > 0 ? 0.5 : -0.5) * s.size[k] * R.col(k);
      return p;
    }
    case Shape::Type::Mesh: {  // the hull's lowest vertex
      const Eigen::Vector3d n_local = R.transpose() * n;
      const Eigen::Vector3d* low = &s.mesh->vertices.front();
      for (const auto& v : s.mesh->vertices)
        if (v.dot(n_local) < low->dot(n_local)) low = &v;
      return T * *low;
    }
    case Shape::Type::Plane: break;
  }
  throw std::logic_error("collision: two planes have no distance");
}

// Signed distance from a point (box frame) to a box of half extents h, the box's closest (or, inside, its nearest
// face's) point, and the outward normal there. Convex in the point, so its minimum along a segment is unimodal.
double pointBox(const Eigen::Vector3d& p, const Eigen::Vector3d& h, Eigen::Vector3d& on_box, Eigen::Vector3d& normal) {
  const Eigen::Vector3d q = p.cwiseAbs() - h;
  if ((q.array() > 0).any()) {
    on_box = p.cwiseMax(-h).cwiseMin(h);
    const Eigen::Vector3d d = p - on_box;
    const double norm = d.norm();
    normal = d / norm;
    return norm;
  }
  int k = 0;  // inside: the nearest face
  q.maxCoeff(&k);
  on_box = p;
  on_box[k] = p[k] >= 0 ? h[k] : -h[k];
  normal.setZero();
  normal[k] = p[k] >= 0 ? 1.0 : -1.0;
  return q[k];
}

// A sphere or capsule (its core segment p0–p1 and radius r, world) against a box: the segment's point of
// smallest signed distance to the box by golden-section search (the distance is convex along the segment), to
// 1e-12 of the segment's length.
Proximity roundBox(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r, const Shape& box, const Eigen::Isometry3d& Tb) {
  const Eigen::Isometry3d inv = Tb.inverse();
  const Eigen::Vector3d a = inv * p0, b = inv * p1, h = 0.5 * box.size;
  Eigen::Vector3d on_box, normal;
  auto f = [&](double t) { return pointBox(a + t * (b - a), h, on_box, normal); };
  double lo = 0, hi = 1;
  if ((b - a).squaredNorm() > 1e-24) {
    constexpr double g = 0.6180339887498949;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
    for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
      if (f1 <= f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - g * (hi - lo);
        f1 = f(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + g * (hi - lo);
        f2 = f(x2);
      }
    }
  }
  // The minimum may sit at an end (the search only narrows towards it).
  double t = 0.5 * (lo + hi);
  double best = f(t);
  for (const double end : {0.0, 1.0})
    if (const double fe = f(end); fe < best) {
      best = fe;
      t = end;
    }
  const Eigen::Vector3d c = a + t * (b - a);
  best = f(t);  // on_box and normal at t
  Proximity p;
  p.distance = best - r;
  p.normal = -(Tb.linear() * normal);  // from the round shape (a) towards the box (b)
  p.point_b = Tb * on_box;
  p.point_a = Tb * c + r * p.normal;  // the round shape's surface point, towards the box
  return p;
}

}  // namespace

void closestPointsOfSegments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                             const Eigen::Vector3d& q1, Eigen::Vector3d& on_p, Eigen::Vector3d& on_q) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-18;
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0;
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;  // parallel: any s; take 0
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  on_p = p0 + s * d1;
  on_q = q0 + t * d2;
}

struct Collider::Fcl {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometry;  // null for planes
  fcl::DistanceRequestd request{true, true};                        // nearest points, signed distance
};

Collider::Collider(std::vector<Shape> shapes) : shapes_(std::move(shapes)), fcl_(std::make_unique<Fcl>()) {
  for (const auto& s : shapes_) {
    if (!s.size.allFinite() || (s.type != Shape::Type::Plane && (s.size.array() < 0).any()))
      throw std::invalid_argument(std::string("collision: a ") + toString(s.type) + (s.name.empty() ? "" : " '" + s.name + "'") +
                                  " has negative or non-finite sizes");
    switch (s.type) {
      case Shape::Type::Sphere: fcl_->geometry.push_back(std::make_shared<fcl::Sphered>(s.size[0])); break;
      case Shape::Type::Capsule: fcl_->geometry.push_back(std::make_shared<fcl::Capsuled>(s.size[0], s.size[1])); break;
      case Shape::Type::Cylinder: fcl_->geometry.push_back(std::make_shared<fcl::Cylinderd>(s.size[0], s.size[1])); break;
      case Shape::Type::Box: fcl_->geometry.push_back(std::make_shared<fcl::Boxd>(s.size[0], s.size[1], s.size[2])); break;
      case Shape::Type::Plane: fcl_->geometry.push_back(nullptr); break;
      case Shape::Type::Mesh: {
        // Zero faces on purpose: FCL then finds support points by scanning every vertex, i.e. GJK/EPA
        // measure the vertices' convex hull exactly. With the mesh's own faces FCL 0.7 walks the edges of
        // any watertight mesh of more than 32 vertices, which is only right for a convex one.
        if (!s.mesh || s.mesh->vertices.empty()) throw std::invalid_argument("collision: a mesh shape without vertices");
        auto vertices = std::make_shared<const std::vector<Eigen::Vector3d>>(s.mesh->vertices);
        fcl_->geometry.push_back(std::make_shared<fcl::Convexd>(vertices, 0, std::make_shared<const std::vector<int>>()));
        break;
      }
    }
  }
}

Collider::~Collider() = default;
Collider::Collider(Collider&&) noexcept = default;
Collider& Collider::operator=(Collider&&) noexcept = default;

bool Collider::analytic(int i, int j) const {
  const Shape &a = shape(i), &b = shape(j);
  const bool box_round = (isRound(a) && b.type == Shape::Type::Box) || (isRound(b) && a.type == Shape::Type::Box);
  return (isRound(a) && isRound(b)) || box_round || a.type == Shape::Type::Plane || b.type == Shape::Type::Plane;
}

Proximity Collider::distance(int i, const Eigen::Isometry3d& world_T_i, int j, const Eigen::Isometry3d& world_T_j) const {
  const Shape &a = shape(i), &b = shape(j);
  const Eigen::Isometry3d Ta = world_T_i * a.pose, Tb = world_T_j * b.pose;
  Proximity p;
  if (isRound(a) && isRound(b)) {
    Eigen::Vector3d a0, a1, b0, b1, ca, cb;
    segment(a, Ta, a0, a1);
    segment(b, Tb, b0, b1);
    closestPointsOfSegments(a0, a1, b0, b1, ca, cb);
    const Eigen::Vector3d d = cb - ca;
    const double norm = d.norm();
    // Coincident axes: any normal is as good; take one across a's axis so that it is at least a direction.
    p.normal = norm > 1e-12 ? Eigen::Vector3d(d / norm) : Eigen::Vector3d(Ta.linear().col(0));
    p.distance = norm - a.size[0] - b.size[0];
    p.point_a = ca + a.size[0] * p.normal;
    p.point_b = cb - b.size[0] * p.normal;
    return p;
  }
  if ((isRound(a) && b.type == Shape::Type::Box) || (isRound(b) && a.type == Shape::Type::Box)) {
    const bool round_first = isRound(a);
    const Shape& round = round_first ? a : b;
    Eigen::Vector3d s0, s1;
    segment(round, round_first ? Ta : Tb, s0, s1);
    Proximity q = roundBox(s0, s1, round.size[0], round_first ? b : a, round_first ? Tb : Ta);
    if (!round_first) {  // report from the box (a) to the round shape (b)
      std::swap(q.point_a, q.point_b);
      q.normal = -q.normal;
    }
    return q;
  }
  if (a.type == Shape::Type::Plane || b.type == Shape::Type::Plane) {
    const bool plane_first = a.type == Shape::Type::Plane;
    const Eigen::Isometry3d& Tp = plane_first ? Ta : Tb;
    const Shape& other = plane_first ? b : a;
    const Eigen::Isometry3d& To = plane_first ? Tb : Ta;
    const Eigen::Vector3d n = Tp.linear().col(2);
    const Eigen::Vector3d low = lowestPoint(other, To, n);
    const double d = n.dot(low - Tp.translation());
    const Eigen::Vector3d on_plane = low - d * n;
    p.distance = d;
    if (plane_first) {
      p.point_a = on_plane;
      p.point_b = low;
      p.normal = n;
    } else {
      p.point_a = low;
      p.point_b = on_plane;
      p.normal = -n;
    }
    return p;
  }
  fcl::DistanceResultd result;
  fcl::distance(fcl_->geometry[static_cast<std::size_t>(i)].get(), Ta, fcl_->geometry[static_cast<std::size_t>(j)].get(), Tb,
                fcl_->request, result);
  p.distance = result.min_distance;
  p.point_a = result.nearest_points[0];
  p.point_b = result.nearest_points[1];
  const Eigen::Vector3d d = p.point_b - p.point_a;
  const double norm = d.norm();
  if (norm > 1e-12) {
    p.normal = (p.distance >= 0 ? 1.0 : -1.0) * d / norm;  // penetrating: b's deepest point is behind a's
  } else {
    const Eigen::Vector3d c = Tb.translation() - Ta.translation();  // touching: centre to centre
    p.normal = c.norm() > 1e-12 ? Eigen::Vector3d(c.normalized()) : Eigen::Vector3d::UnitZ();
  }
  return p;
}

}  // namespace mot::collision

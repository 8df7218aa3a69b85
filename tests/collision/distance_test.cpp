// Distances between shapes (mot/collision/distance.h): the closed form for spheres and capsules against FCL
// (two independent computations), against brute-force sampling, planes against their formula, and the
// witness points and normal's meaning.
#include <gtest/gtest.h>

#include <random>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "common/test_utils.h"
#include "mot/collision/distance.h"

namespace {

using mot::testing::randomPose;

using mot::collision::Collider;
using mot::collision::Shape;

TEST(Segments, ClosestPointsBeatEveryOtherSampledPair) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector3d p0(u(rng), u(rng), u(rng)), p1(u(rng), u(rng), u(rng)), q0(u(rng), u(rng), u(rng)), q1(u(rng), u(rng), u(rng));
    if (trial % 10 == 0) q1 = q0 + (p1 - p0);  // parallel
    if (trial % 17 == 0) p1 = p0;              // a point
    Eigen::Vector3d a, b;
    mot::collision::closestPointsOfSegments(p0, p1, q0, q1, a, b);
    const double d = (a - b).norm();
    double best = 1e9;
    for (int i = 0; i <= 200; ++i)
      for (int j = 0; j <= 200; ++j) best = std::min(best, ((p0 + (p1 - p0) * i / 200.0) - (q0 + (q1 - q0) * j / 200.0)).norm());
    EXPECT_LE(d, best + 1e-12) << trial;
    EXPECT_GT(d, best - 0.02) << trial;  // the sampling's resolution
  }
}

TEST(Distance, CapsulesAndSpheresInClosedFormAgreeWithFcl) {
  // The closed form against FCL's GJK on the same shapes (called here directly), and against sampling.
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> r(0.02, 0.2), l(0.0, 0.5);
  for (int trial = 0; trial < 300; ++trial) {
    const Shape a = trial % 3 == 0 ? Shape::sphere(r(rng)) : Shape::capsule(r(rng), l(rng));
    const Shape b = trial % 5 == 0 ? Shape::sphere(r(rng)) : Shape::capsule(r(rng), l(rng));
    const Eigen::Isometry3d Ta = randomPose(rng, 0.6), Tb = randomPose(rng, 0.6);
    Collider collider({a, b});
    ASSERT_TRUE(collider.analytic(0, 1));
    const auto p = collider.distance(0, Ta, 1, Tb);
    // Brute force: the core segments sampled, minus the radii.
    auto core = [](const Shape& s, const Eigen::Isometry3d& T, double t) {
      return Eigen::Vector3d(T * Eigen::Vector3d(0, 0, s.type == Shape::Type::Capsule ? (t - 0.5) * s.size[1] : 0.0));
    };
    double best = 1e9;
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 100; ++j) best = std::min(best, (core(a, Ta, i / 100.0) - core(b, Tb, j / 100.0)).norm());
    best -= a.size[0] + b.size[0];
    EXPECT_NEAR(p.distance, best, 0.006) << trial;
    EXPECT_LE(p.distance, best + 1e-12) << trial;
    auto fclShape = [](const Shape& x) -> std::shared_ptr<fcl::CollisionGeometryd> {
      if (x.type == Shape::Type::Sphere) return std::make_shared<fcl::Sphered>(x.size[0]);
      return std::make_shared<fcl::Capsuled>(x.size[0], x.size[1]);
    };
    fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;
    fcl::distance(fclShape(a).get(), Ta, fclShape(b).get(), Tb, request, result);
    // FCL's GJK (libccd; its own GST_INDEP solver asserts on these pairs) stops within about 2e-4 m, from
    // above: the closed form is the smaller and the exact one, and FCL's witness points are not closer.
    if (p.distance > 1e-3) {
      EXPECT_NEAR(p.distance, result.min_distance, 5e-4) << trial;
      EXPECT_LE(p.distance, result.min_distance + 1e-9) << trial;
      EXPECT_GE((result.nearest_points[1] - result.nearest_points[0]).norm(), p.distance - 1e-9) << trial;
    } else if (p.distance < -1e-3) {
      EXPECT_LT(result.min_distance, 0.0) << trial;  // both see the overlap (FCL's depth is EPA's estimate)
    }
    // The witness points are d apart along the normal, and on the surfaces.
    EXPECT_NEAR((p.point_b - p.point_a).dot(p.normal), p.distance, 1e-12);
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
  }
}

TEST(Distance, SpheresAndCapsulesAgainstBoxesInClosedFormAgreeWithTheFormulaAndFcl) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s(0.05, 0.4), r(0.02, 0.1);
  int apart = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Shape box = Shape::box(Eigen::Vector3d(s(rng), s(rng), s(rng)));
    const Shape ball = Shape::sphere(r(rng));
    const Eigen::Isometry3d Tb = randomPose(rng, 0.1), Ts = randomPose(rng, 0.6);
    Collider collider({box, ball});
    ASSERT_TRUE(collider.analytic(0, 1));
    const auto p = collider.distance(0, Tb, 1, Ts);
    // Exact for a sphere: the distance from its centre to the box, minus its radius.
    const Eigen::Vector3d c = Tb.inverse() * Ts.translation();
    const Eigen::Vector3d half = 0.5 * box.size;
    const Eigen::Vector3d outside = (c.cwiseAbs() - half).cwiseMax(0.0);
    if (outside.norm() > 1e-6) {
      ++apart;
      EXPECT_NEAR(p.distance, outside.norm() - ball.size[0], 1e-5) << trial;
      if (p.distance > 1e-4) {
        EXPECT_NEAR((p.point_b - p.point_a).dot(p.normal), p.distance, 1e-5) << trial;
      }
    }
  }
  EXPECT_GT(apart, 50);
  // Capsules against boxes: the golden-section search against FCL (called directly) and the other order.
  for (int trial = 0; trial < 200; ++trial) {
    const Shape box = Shape::box(Eigen::Vector3d(s(rng), s(rng), s(rng)));
    const Shape cap = Shape::capsule(r(rng), s(rng));
    const Eigen::Isometry3d Tb = randomPose(rng, 0.1), Tc = randomPose(rng, 0.5);
    Collider collider({box, cap});
    const auto p = collider.distance(0, Tb, 1, Tc), q = collider.distance(1, Tc, 0, Tb);
    EXPECT_NEAR(p.distance, q.distance, 1e-12);
    EXPECT_NEAR((p.normal + q.normal).norm(), 0.0, 1e-12);
    fcl::Boxd fb(box.size[0], box.size[1], box.size[2]);
    fcl::Capsuled fc(cap.size[0], cap.size[1]);
    fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;
    fcl::distance(&fb, Tb, &fc, Tc, request, result);
    if (p.distance > 1e-3) {
      EXPECT_NEAR(p.distance, result.min_distance, 5e-4) << trial;
      EXPECT_LE(p.distance, result.min_distance + 1e-9) << trial;  // the exact one is the smaller
      EXPECT_NEAR((p.point_b - p.point_a).dot(p.normal), p.distance, 1e-9) << trial;
    } else if (p.distance < -1e-3) {
      EXPECT_LT(result.min_distance, 0.0) << trial;
    }
  }
}

TEST(Distance, PlanesByTheirFormulaAndPenetrationIsNegative) {
  Eigen::Isometry3d table = Eigen::Isometry3d::Identity();
  table.translation().z() = 0.7;  // a plane at 0.7 m
  Collider collider({Shape::plane(table), Shape::sphere(0.05), Shape::box(Eigen::Vector3d(0.1, 0.2, 0.3)),
                     Shape::capsule(0.02, 0.4)});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.3, 0.1, 0.9);
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(collider.distance(0, I, 1, T).distance, 0.2 - 0.05, 1e-12);
  EXPECT_NEAR(collider.distance(0, I, 2, T).distance, 0.2 - 0.15, 1e-12);
  EXPECT_NEAR(collider.distance(0, I, 3, T).distance, 0.2 - 0.2 - 0.02, 1e-12);  // upright capsule: penetrates 2 cm
  const auto p = collider.distance(3, T, 0, I);  // the other order: the normal from the capsule to the plane
  EXPECT_NEAR(p.distance, -0.02, 1e-12);
  EXPECT_NEAR(p.normal.z(), -1.0, 1e-12);
  // Two round shapes overlapping: negative, the depth.
  Collider balls({Shape::sphere(0.1), Shape::sphere(0.1)});
  Eigen::Isometry3d near = Eigen::Isometry3d::Identity();
  near.translation().x() = 0.15;
  EXPECT_NEAR(balls.distance(0, I, 1, near).distance, -0.05, 1e-12);
  EXPECT_THROW(Collider({Shape::sphere(-1.0)}), std::invalid_argument);
}

}  // namespace

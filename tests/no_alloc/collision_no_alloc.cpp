// The collision constraints' update() does not touch the heap: the closed-form pairs (capsules, spheres,
// boxes against them, planes) and the constraint's own work allocate nothing. FCL's pairs (a box, a cylinder) are isolated and
// measured: FCL 0.7 converts both shapes to libccd objects on the heap at every query (2 allocations, freed at
// its end), which this test pins so that a change is seen.
#include <gtest/gtest.h>

#include "common/alloc_counter.h"
#include "common/test_utils.h"
#include "mot/constraints/velocity/collision_avoidance.h"
#include "mot/collision/distance.h"
#include "mot/constraints/velocity/self_collision.h"

namespace {

using mot::testing::AllocationCounter;
namespace vc = mot::constraints::velocity;

TEST(CollisionNoAlloc, SelfCollisionUpdateDoesNotAllocate) {
  const std::string urdf = mot::testing::modelPath("coman/coman.urdf");
  auto model = mot::model::loadModel(urdf, mot::testing::loadOptions(false, mot::testing::modelPath("coman/coman.srdf")));
  Eigen::VectorXd q = mot::model::qOf(*model, {{"LElbj", -1.2}, {"LShSag", -0.6}, {"LShLat", -0.2}});
  model->setJointPosition(q);
  model->update();
  mot::collision::RobotGeometry geometry(*model, urdf);
  // Every pair but the two feet against each other (box–box goes through FCL): the closed-form pairs.
  std::vector<std::pair<int, int>> round;
  for (const auto& [a, b] : geometry.selfCollisionPairs(model->srdf())) {
    int boxes = 0;
    for (const int l : {a, b}) {
      bool box = false;
      for (const auto& s : geometry.links()[static_cast<std::size_t>(l)].shapes) box |= s.type == mot::collision::Shape::Type::Box;
      boxes += box;
    }
    if (boxes < 2) round.emplace_back(a, b);
  }
  vc::DamperOptions o;
  o.d_i = 0.3;  // many pairs within reach, many rows filled
  vc::SelfCollision self(model, geometry, o, round, {}, false, "self");
  self.update();
  for (int cycle = 0; cycle < 5; ++cycle) {
    q[model->jointIndexQ("LElbj")] += 0.05;
    model->setJointPosition(q);
    model->update();
    AllocationCounter counter;
    self.update();
    EXPECT_EQ(counter.count(), 0u) << "cycle " << cycle;
  }
  EXPECT_GT(self.withinInfluence(), 10);
}

TEST(CollisionNoAlloc, WhatFclAllocatesPerBoxQuery) {
  const std::string urdf = mot::testing::modelPath("panda/panda.urdf");
  auto model = mot::model::loadModel(urdf);
  Eigen::VectorXd q = 0.5 * (model->qMin() + model->qMax());
  model->setJointPosition(q);
  model->update();
  mot::collision::RobotGeometry geometry(*model, urdf);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = model->getPose("panda_hand").translation() - Eigen::Vector3d(0, 0, 0.2);
  vc::DamperOptions o;
  o.d_i = 0.5;
  vc::CollisionAvoidance table(model, geometry, {mot::collision::Shape::box(Eigen::Vector3d(0.6, 0.6, 0.05), pose)}, o, {}, "table");
  table.update();
  AllocationCounter counter;
  table.update();
  const auto allocations = counter.count();
  int fcl_pairs = 0;  // the fingers' boxes against the table box (box–box); the capsules are closed form
  for (int k = 0; k < table.pairs(); ++k) fcl_pairs += !table.analytic(k);
  std::printf("FCL: %zu heap allocations in one update, %d of %d pairs through FCL (%.1f per FCL query)\n", allocations,
              fcl_pairs, table.pairs(), static_cast<double>(allocations) / std::max(fcl_pairs, 1));
  EXPECT_EQ(table.withinInfluence(), table.pairs());  // d_i 0.5 m: every pair is queried (none culled)
  EXPECT_GT(fcl_pairs, 0);
  EXPECT_EQ(allocations, 2u * static_cast<std::size_t>(fcl_pairs));
}

TEST(CollisionNoAlloc, WhatFclAllocatesPerMeshQuery) {
  // A mesh (its convex hull, through FCL's Convex) against a sphere: measured and pinned like the boxes.
  // FCL 0.7 builds libccd's view of a Convex at every query: 10 allocations (an 8-vertex hull).
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.1 : -0.1, i & 4 ? 0.1 : -0.1);
  auto mesh = std::make_shared<mot::collision::TriangleMesh>();
  mesh->vertices = v;
  mesh->triangles = {{0, 1, 2}};
  mot::collision::Collider c({mot::collision::Shape::convexMesh(mesh), mot::collision::Shape::sphere(0.05)});
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0.3, 0.1, 0.05);
  c.distance(0, Eigen::Isometry3d::Identity(), 1, T);
  AllocationCounter counter;
  const double d = c.distance(0, Eigen::Isometry3d::Identity(), 1, T).distance;
  const auto allocations = counter.count();
  std::printf("FCL: %zu heap allocations per mesh-sphere query\n", allocations);
  EXPECT_NEAR(d, 0.2 - 0.05, 3e-4);
  EXPECT_EQ(allocations, 10u);
}

}  // namespace

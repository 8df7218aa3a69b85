// SelfCollision and CollisionAvoidance (mot/constraints/velocity/collision_damper.h): the geometry and its pairs,
// the distance Jacobian against finite differences, and closed loops at 1 kHz that would collide without the
// constraint and keep d ≥ d_s − 1e-4 with it.
#include <gtest/gtest.h>

#include <random>

#include "common/test_utils.h"
#include "mot/constraints/velocity/collision_avoidance.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/self_collision.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/postural.h"

namespace {

namespace vc = mot::constraints::velocity;
using mot::collision::RobotGeometry;

struct Robot {
  std::shared_ptr<mot::model::ModelInterface> model;
  std::string urdf;
};

Robot coman() {  // fixed base: the arms against the trunk
  Robot r{mot::model::loadModel(mot::testing::modelPath("coman/coman.urdf"), mot::testing::loadOptions(false, mot::testing::modelPath("coman/coman.srdf"))),
          mot::testing::modelPath("coman/coman.urdf")};
  Eigen::VectorXd q = mot::model::qOf(*r.model, {{"LShSag", -0.3}, {"RShSag", -0.3}, {"LElbj", -0.8}, {"RElbj", -0.8},
                                                 {"LShLat", 0.25}, {"RShLat", -0.25}});
  r.model->setJointPosition(q);
  r.model->update();
  return r;
}

TEST(RobotGeometry, ComanHasItsFeetBoxesFittedCapsulesAndFilteredPairs) {
  auto r = coman();
  RobotGeometry g(*r.model, r.urdf);
  // The foot's box is its body's only shape: the sole frame on the same body is not fitted.
  EXPECT_FALSE(g.link("LFoot").fitted);
  ASSERT_EQ(g.link("LFoot").shapes.size(), 1u);
  EXPECT_TRUE(g.link("l_sole").shapes.empty());
  EXPECT_EQ(g.link("l_sole").body, g.link("LFoot").body);
  int boxes = 0, fitted = 0, with_shapes = 0;
  for (const auto& l : g.links()) {
    for (const auto& s : l.shapes) boxes += s.type == mot::collision::Shape::Type::Box;
    fitted += l.fitted && !l.shapes.empty();
    with_shapes += !l.shapes.empty();
  }
  EXPECT_EQ(boxes, 2);
  EXPECT_GT(fitted, 10);
  EXPECT_GT(g.meshesSkipped(), 10);
  const auto pairs = g.selfCollisionPairs(r.model->srdf());
  const auto all = g.selfCollisionPairs({});
  EXPECT_LT(pairs.size(), all.size());  // the SRDF's disable_collisions removed some
  EXPECT_GT(pairs.size(), 10u);
  // Adjacent bodies never pair: the forearm and the upper arm.
  for (const auto& [a, b] : all) {
    const std::string na = g.links()[static_cast<std::size_t>(a)].link, nb = g.links()[static_cast<std::size_t>(b)].link;
    EXPECT_FALSE((na == "LElb" && nb == "LForearm") || (na == "LForearm" && nb == "LElb")) << na << "/" << nb;
  }
  std::printf("COMAN: %d links with shapes, %d fitted; %zu pairs after the SRDF filter (%zu before)\n", with_shapes, fitted,
              pairs.size(), all.size());
  // A radius given per link replaces the default; bad ones are named.
  RobotGeometry thick(*r.model, r.urdf, {{{"LForearm", 0.07}}});
  for (const auto& s : thick.link("LForearm").shapes) EXPECT_DOUBLE_EQ(s.size[0], 0.07);
  EXPECT_THROW(RobotGeometry(*r.model, r.urdf, {{{"LForarm", 0.07}}}), std::invalid_argument);
  EXPECT_THROW(RobotGeometry(*r.model, r.urdf, {{{"LForearm", -0.07}}}), std::invalid_argument);
  EXPECT_THROW((void)g.pairsOf({{"LForearm", "Nowhere"}}), std::invalid_argument);
}

TEST(CollisionDamper, RowsAreTheDistanceRateByFiniteDifferences) {
  auto r = coman();
  RobotGeometry g(*r.model, r.urdf);
  vc::DamperOptions o;
  o.d_i = 0.5;  // many pairs in range
  o.max_rows = 8;
  vc::SelfCollision self(r.model, g, o, {}, {}, false, "self");
  std::mt19937 rng(4);
  std::normal_distribution<double> normal;
  const Eigen::VectorXd q0 = r.model->getJointPosition();
  int checked = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = q0 + 0.2 * Eigen::VectorXd::NullaryExpr(q0.size(), [&](Eigen::Index) { return normal(rng); });
    r.model->setJointPosition(q);
    r.model->update();
    self.update();
    const Eigen::VectorXd v = Eigen::VectorXd::NullaryExpr(r.model->nv(), [&](Eigen::Index) { return normal(rng); });
    for (int row = 0; row < std::min({self.withinInfluence(), o.max_rows, 3}); ++row) {
      const int k = self.rowPair(row);  // the pair behind the row; its distance at q ± h v
      ASSERT_GE(k, 0);
      const double predicted = self.A().row(row).dot(v);
      const double h = 1e-6;
      auto distanceAt = [&](double s) {
        r.model->setJointPosition(q + s * v);
        r.model->update();
        self.update();
        return self.proximity(k).distance;
      };
      const double fd = (distanceAt(h) - distanceAt(-h)) / (2 * h);
      r.model->setJointPosition(q);
      r.model->update();
      self.update();
      // Exact distances differentiate to 1e-5; FCL's (GJK, stopped at ~1e-4 m) only to a few 1e-3.
      const double tolerance = self.analytic(k) ? 1e-5 : 5e-3;
      EXPECT_NEAR(predicted, fd, tolerance * (1 + std::abs(fd))) << self.pairName(k) << " trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 15);
}

// Drives `link` at `target` (world) for `cycles` at 1 kHz; returns the smallest distance the measuring damper saw.
double driveInto(const std::shared_ptr<mot::model::ModelInterface>& model, const std::string& link, const Eigen::Vector3d& target,
                 const mot::constraints::Constraint::Ptr& guard, vc::CollisionDamper& meter, int cycles, int* failures = nullptr) {
  const double dt = 1e-3;
  auto reach = std::make_shared<mot::tasks::velocity::Cartesian>(model, link, "world", "reach");
  Eigen::Isometry3d T = reach->reference();
  T.translation() = target;
  reach->setReference(T);
  reach->setLambda(5.0);
  auto posture = std::make_shared<mot::tasks::velocity::Postural>(model);
  auto vlimits = std::make_shared<vc::VelocityLimits>(model);
  auto jlimits = std::make_shared<vc::JointLimits>(model, dt);
  auto top = (reach % mot::Rows{0, 1, 2}) / posture << jlimits << vlimits;
  mot::stack::AutoStack stack(guard ? (top << guard) : top);
  mot::solvers::Ihqp solver(stack.problem());
  Eigen::VectorXd q = model->getJointPosition(), v = Eigen::VectorXd::Zero(model->nv());
  double closest = 1e9;
  for (int k = 0; k < cycles; ++k) {
    model->setJointPosition(q);
    model->update();
    stack.update();
    meter.update();
    closest = std::min(closest, meter.minimumDistance());

    const auto status = solver.solve(stack.problem(), v);
    if (status != mot::solvers::Status::Optimal && failures) ++*failures;
    stack.afterSolve(status, v);
    model->integrate(q, v, dt, q);
  }
  return closest;
}

TEST(SelfCollision, AWristDrivenThroughTheTrunkStopsAtTheSafetyDistance) {
  vc::DamperOptions o;  // d_s 2 cm, d_i 10 cm, ξ 0.2 m/s
  double without = 0, with = 0;
  int failures = 0;
  for (const bool guarded : {false, true}) {
    auto r = coman();
    RobotGeometry g(*r.model, r.urdf);
    auto guard = std::make_shared<vc::SelfCollision>(r.model, g, o, std::vector<std::pair<int, int>>{}, std::vector<std::pair<int, int>>{}, false, "self");
    vc::SelfCollision meter(r.model, g, o, {}, {}, false, "meter");
    const Eigen::Vector3d target = r.model->getPose("torso").translation() + Eigen::Vector3d(0.0, -0.05, 0.0);
    const double d = driveInto(r.model, "l_wrist", target, guarded ? guard : nullptr, meter, 3000, guarded ? &failures : nullptr);
    (guarded ? with : without) = d;
    if (guarded) {
      std::printf("SelfCollision: %d link pairs (%zu dropped at the start), closest %.4f m (d_s %.3f), %d failed cycles\n",
                  guard->linkPairs(), guard->droppedPairs().size(), d, o.d_s, failures);
    }
  }
  EXPECT_LT(without, 0.0) << "the target is inside the trunk: without the constraint the arm goes through it";
  EXPECT_GE(with, o.d_s - 1e-4);
  EXPECT_EQ(failures, 0);
}

TEST(SelfCollision, PairsCloserThanTheSafetyDistanceAreDroppedByNameWithTheirDistanceOrKept) {
  auto r = coman();
  RobotGeometry g(*r.model, r.urdf);
  vc::DamperOptions o;
  o.d_s = 0.08;  // wider than most clearances of COMAN's fitted capsules at this posture
  o.d_i = 0.2;
  ::testing::internal::CaptureStderr();
  vc::SelfCollision k(r.model, g, o, {}, {}, false, "wide");
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_FALSE(k.droppedPairs().empty());
  EXPECT_EQ(k.candidatePairs(), static_cast<int>(g.selfCollisionPairs(r.model->srdf()).size()));
  // Each dropped pair's distance is the closest of its shapes' distances, measured here independently.
  for (const auto& d : k.droppedPairs()) {
    EXPECT_LT(d.distance, o.d_s) << d.links;
    const auto slash = d.links.find('/');
    const auto pair = g.pairsOf({{d.links.substr(0, slash), d.links.substr(slash + 1)}}).front();
    const auto &la = g.links()[static_cast<std::size_t>(pair.first)], &lb = g.links()[static_cast<std::size_t>(pair.second)];
    std::vector<mot::collision::Shape> shapes = la.shapes;
    shapes.insert(shapes.end(), lb.shapes.begin(), lb.shapes.end());
    mot::collision::Collider c(shapes);
    Eigen::Isometry3d Ta, Tb;
    r.model->getPose(la.link_id, Ta);
    r.model->getPose(lb.link_id, Tb);
    double closest = 1e9;
    for (std::size_t i = 0; i < la.shapes.size(); ++i)
      for (std::size_t j = 0; j < lb.shapes.size(); ++j)
        closest = std::min(closest, c.distance(static_cast<int>(i), Ta, static_cast<int>(la.shapes.size() + j), Tb).distance);
    EXPECT_NEAR(d.distance, closest, 1e-12) << d.links;
  }
  // More than a quarter dropped: warned once, naming the constraint and the count.
  const bool many = k.droppedPairs().size() > vc::kDroppedPairsWarning * k.candidatePairs();
  EXPECT_EQ(err.find("SelfCollision 'wide': " + std::to_string(k.droppedPairs().size()) + " of its") != std::string::npos, many) << err;
  std::printf("SelfCollision with d_s %.2f m: %zu of %d pairs dropped\n", o.d_s, k.droppedPairs().size(), k.candidatePairs());

  // Kept by name, or all of them.
  const auto& first = k.droppedPairs().front().links;
  const auto slash = first.find('/');
  vc::SelfCollision one(r.model, g, o, {}, g.pairsOf({{first.substr(0, slash), first.substr(slash + 1)}}), false, "one");
  EXPECT_EQ(one.droppedPairs().size() + 1, k.droppedPairs().size());
  EXPECT_EQ(one.linkPairs(), k.linkPairs() + 1);
  vc::SelfCollision all(r.model, g, o, {}, {}, true, "all");
  EXPECT_TRUE(all.droppedPairs().empty());
  EXPECT_EQ(all.linkPairs(), k.candidatePairs());
}

TEST(CollisionAvoidance, AHandDrivenIntoATableStopsAboveIt) {
  auto panda = mot::model::loadModel(mot::testing::modelPath("panda/panda.urdf"));
  const std::string urdf = mot::testing::modelPath("panda/panda.urdf");
  Eigen::VectorXd q = 0.5 * (panda->qMin() + panda->qMax());
  panda->setJointPosition(q);
  panda->update();
  const Eigen::Vector3d hand = panda->getPose("panda_hand").translation();
  // A table top 30 cm below the hand's origin (its fingers reach 10 cm down), the target 15 cm under its surface.
  Eigen::Isometry3d top = Eigen::Isometry3d::Identity();
  top.translation() = hand - Eigen::Vector3d(0, 0, 0.30 + 0.025);
  auto table = mot::collision::Shape::box(Eigen::Vector3d(0.6, 0.6, 0.05), top);
  table.name = "table";
  RobotGeometry g(*panda, urdf);
  vc::DamperOptions o;
  const std::vector<std::string> links = {"panda_hand", "panda_link7", "panda_leftfinger", "panda_rightfinger"};
  double with = 0, without = 0;
  int failures = 0;
  for (const bool guarded : {false, true}) {
    panda->setJointPosition(q);
    panda->update();
    auto guard = std::make_shared<vc::CollisionAvoidance>(panda, g, std::vector{table}, o, links, "table");
    vc::CollisionAvoidance meter(panda, g, std::vector{table}, o, links, "meter");
    meter.update();
    EXPECT_GT(meter.minimumDistance(), o.d_i) << "the hand starts clear of the table";
    const double d = driveInto(panda, "panda_hand", hand - Eigen::Vector3d(0, 0, 0.45), guarded ? guard : nullptr, meter, 3000,
                               guarded ? &failures : nullptr);
    (guarded ? with : without) = d;
  }
  std::printf("CollisionAvoidance: closest %.4f m with, %.4f m without (d_s %.3f)\n", with, without, o.d_s);
  EXPECT_LT(without, 0.0);
  EXPECT_GE(with, o.d_s - 1e-4);
  EXPECT_EQ(failures, 0) << "a target behind the obstacle is a task the stack cannot attain, not a failure";
}

TEST(CollisionDamper, BadInputIsNamed) {
  auto r = coman();
  RobotGeometry g(*r.model, r.urdf);
  for (const auto& o : {vc::DamperOptions{-0.01, 0.1, 0.2, 16}, vc::DamperOptions{0.05, 0.05, 0.2, 16},
                        vc::DamperOptions{0.02, 0.1, 0.0, 16}, vc::DamperOptions{0.02, 0.1, 0.2, 0}})
    EXPECT_THROW(vc::SelfCollision(r.model, g, o, {}, {}, false, "self"), std::invalid_argument);
  EXPECT_THROW(vc::CollisionAvoidance(r.model, g, {}, {}, {}, "env"), std::invalid_argument);  // no obstacles
  try {
    vc::CollisionAvoidance(r.model, g, {mot::collision::Shape::sphere(0.1)}, {}, {"LForarm"}, "env");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LForearm"), std::string::npos) << e.what();
  }
}

}  // namespace

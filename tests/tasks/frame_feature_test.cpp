// FrameFeature (mot/tasks/frame_feature.h), the kinematics under both Cartesian families: its J against
// finite differences of its pose, its twist against J v, its J̇v against finite differences of J v along v,
// for a point off the link origin, in the world and relative to a moving link (random COMAN states). Then
// the two Cartesian tasks on it: the same rows for the same options, and body-frame rows that are the
// base-frame ones rotated into the link's axes.
#include <gtest/gtest.h>

#include <random>

#include "common/test_utils.h"
#include "mot/common/math.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/frame_feature.h"
#include "mot/tasks/velocity/cartesian.h"

using Eigen::MatrixXd;
using Eigen::VectorXd;
using mot::model::Vector6d;
using mot::tasks::FrameFeature;

namespace {

using State = mot::testing::RandomMotion;
State randomState(std::mt19937& rng) { return mot::testing::randomComanMotion(rng); }

struct Case {
  const char* link;
  const char* base;
  Eigen::Vector3d offset;
};

const Case kCases[] = {
    {"LSoftHand", "world", {0.05, -0.02, 0.1}},
    {"LSoftHand", "DWYTorso", {0.05, -0.02, 0.1}},
    {"r_sole", "RSoftHand", {-0.1, 0.03, 0.0}},  // both links move with the base and the arm
    {"r_sole", "world", {0.0, 0.0, 0.0}},
};

}  // namespace

TEST(FrameFeature, JacobianTwistAndJdotVMatchFiniteDifferences) {
  std::mt19937 rng(17);
  const double eps = 1e-6;
  for (int trial = 0; trial < 6; ++trial) {
    State s = randomState(rng);
    const VectorXd qp = s.along(eps), qm = s.along(-eps);
    for (const Case& c : kCases) {
      FrameFeature f(*s.model, c.link, c.base);
      f.setOffset(c.offset);
      const std::string what = std::string(c.link) + " in " + c.base + ", trial " + std::to_string(trial);
      // Pose and J v at q ⊕ εv and q ⊖ εv.
      s.set(qp);
      f.update();
      const Eigen::Isometry3d Tp = f.pose();
      const VectorXd Jvp = f.J() * s.v;
      s.set(qm);
      f.update();
      const Eigen::Isometry3d Tm = f.pose();
      const VectorXd Jvm = f.J() * s.v;
      s.set(s.q);
      f.update();
      f.updateRates();
      // ẋ from the pose: ṗ and ω = log(R(+) R(−)ᵀ) / 2ε (base frame).
      Vector6d xdot;
      xdot.head<3>() = (Tp.translation() - Tm.translation()) / (2 * eps);
      xdot.tail<3>() = mot::rotationLog(Tp.linear() * Tm.linear().transpose()) / (2 * eps);
      const VectorXd Jv = f.J() * s.v;
      EXPECT_LT((Jv - xdot).norm(), 1e-6 * std::max(1.0, xdot.norm())) << what;
      EXPECT_LT((f.twist() - Jv).norm(), 1e-10 * std::max(1.0, Jv.norm())) << what;
      const VectorXd jdv = (Jvp - Jvm) / (2 * eps);
      EXPECT_LT((f.jdotV() - jdv).norm(), 1e-5 * std::max(1.0, jdv.norm())) << what;
      // The point is where the offset says, in the base frame.
      Eigen::Isometry3d link_in_base = c.base == std::string("world")
                                           ? s.model->getPose(c.link)
                                           : s.model->getPose(c.base).inverse() * s.model->getPose(c.link);
      EXPECT_LT((f.pose().translation() - link_in_base * c.offset).norm(), 1e-12) << what;
    }
  }
}

TEST(FrameFeature, BothCartesianFamiliesShareItsRowsAndOptions) {
  std::mt19937 rng(23);
  State s = randomState(rng);
  namespace vt = mot::tasks::velocity;
  namespace at = mot::tasks::acceleration;
  const Eigen::Vector3d offset(0.02, 0.0, -0.08);
  for (const Case& c : kCases) {
    vt::Cartesian vel(s.model, c.link, c.base, "v");
    at::Cartesian acc(s.model, c.link, c.base, "a");
    vel.setOffset(offset);
    acc.setOffset(offset);
    vel.resetReference();
    acc.resetReference();
    vel.update();
    acc.update();
    EXPECT_LT((vel.A() - acc.A()).norm(), 1e-14) << c.link;
    EXPECT_LT((vel.pose().matrix() - acc.pose().matrix()).norm(), 1e-14) << c.link;
    EXPECT_LT(acc.error().norm(), 1e-12) << c.link;  // the reset reference sits on the point

    // Body frame: the base-frame equation's rows in the link's axes, references given in those axes.
    Eigen::Isometry3d ref = acc.pose();
    ref.translation() += Eigen::Vector3d(0.01, -0.02, 0.03);
    ref.linear() = mot::rotationExp(Eigen::Vector3d(0.1, 0.0, -0.05)) * ref.linear();
    Vector6d twist_ref, acc_ref;
    twist_ref << 0.1, 0.2, -0.1, 0.3, -0.2, 0.1;
    acc_ref << -1.0, 0.5, 2.0, 0.1, 0.2, -0.3;
    acc.setGains(50.0, 9.0);
    acc.setReference(ref, twist_ref, acc_ref);
    acc.update();
    const MatrixXd A_base = acc.A();
    const VectorXd b_base = acc.b();
    MatrixXd Rt6 = MatrixXd::Zero(6, 6);
    Rt6.topLeftCorner<3, 3>() = acc.pose().linear().transpose();
    Rt6.bottomRightCorner<3, 3>() = acc.pose().linear().transpose();
    acc.setBodyFrame(true);
    acc.setReference(ref, Rt6 * twist_ref, Rt6 * acc_ref);
    acc.update();
    EXPECT_LT((acc.A() - Rt6 * A_base).norm(), 1e-12) << c.link;
    EXPECT_LT((acc.b() - Rt6 * b_base).norm(), 1e-10 * b_base.norm()) << c.link;
    // velocity::Cartesian's body frame is the same rotation of its rows.
    vel.update();
    const MatrixXd Av = vel.A();
    vel.setBodyFrame(true);
    vel.update();
    EXPECT_LT((vel.A() - Rt6 * Av).norm(), 1e-12) << c.link;
  }
}

TEST(FrameFeature, UnknownLinksAreNamed) {
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  mot::testing::expectInvalidArgument([&] { FrameFeature(*model, "LSoftHnd"); }, "LSoftHand");
  mot::testing::expectInvalidArgument([&] { FrameFeature(*model, "LSoftHand", "DWYTorsoo"); }, "DWYTorso");
}

// A trajectory's rates are base-frame (Task::setPointReference); body-frame rows take them in the link's axes.
TEST(FrameFeature, BodyFrameRowsTakeATrajectorysRatesInTheLinksAxes) {
  std::mt19937 rng(37);
  State s = randomState(rng);
  s.v.setZero();
  s.set(s.q);
  namespace vt = mot::tasks::velocity;
  namespace at = mot::tasks::acceleration;
  const Eigen::Vector3d rate(0.1, -0.2, 0.3);
  vt::Cartesian vel(s.model, "LSoftHand", "DWYTorso", "v");
  at::Cartesian acc(s.model, "LSoftHand", "DWYTorso", "a");
  vel.setBodyFrame(true);
  acc.setBodyFrame(true);
  vel.update();
  acc.update();
  const Eigen::Matrix3d Rt = vel.pose().linear().transpose();
  vel.setLambda(0.0);
  vel.setPointReference(vel.pose().translation(), rate, Eigen::Vector3d::Zero());
  vel.update();
  EXPECT_LT((vel.b().head<3>() - Rt * rate).norm(), 1e-12);  // b = ξ_ref (body) at λ = 0
  acc.setGains(0.0, 0.0);
  acc.setPointReference(acc.pose().translation(), Eigen::Vector3d::Zero(), rate);
  acc.update();
  EXPECT_LT((acc.b().head<3>() - Rt * rate).norm(), 1e-12);  // b = ẍ_ref (body) at rest, gains 0
}

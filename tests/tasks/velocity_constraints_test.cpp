// Velocity constraints on real robots: bounds and rows equal their defining formulas, and a step that
// saturates them lands exactly on the position limit / plane / support polygon edge.
#include <gtest/gtest.h>

#include <random>

#include "common/finite_difference.h"
#include "common/test_utils.h"
#include "mot/constraints/velocity/cartesian_position.h"
#include "mot/constraints/velocity/cartesian_velocity.h"
#include "mot/constraints/velocity/com_velocity.h"
#include "mot/constraints/velocity/convex_hull.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/minimum_velocity.h"
#include "tasks/stack_helpers.h"
#include "mot/common/math.h"

using namespace mot;
namespace cv = mot::constraints::velocity;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {
using mot::testing::coman;
using mot::testing::panda;
using mot::testing::setState;
using mot::kInf;
}  // namespace

TEST(VelocityConstraints, JointLimitsReachTheLimitInOneStep) {
  for (const char* robot : {"coman", "panda"}) {
    auto model = std::string(robot) == "coman" ? coman() : panda();
    std::mt19937 rng(20);
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    const double dt = 0.01;
    cv::JointLimits jl(model, dt);
    jl.update();
    const int first = model->isFloatingBase() ? 6 : 0;
    for (int i = 0; i < first; ++i) {
      EXPECT_EQ(jl.lowerBound()[i], -kInf);
      EXPECT_EQ(jl.upperBound()[i], kInf);
    }
    VectorXd q_up(model->nq()), q_lo(model->nq());
    model->integrate(q, jl.upperBound().cwiseMin(1e6).cwiseMax(-1e6), dt, q_up);
    model->integrate(q, jl.lowerBound().cwiseMin(1e6).cwiseMax(-1e6), dt, q_lo);
    const int off = model->nq() - model->nv();
    for (int i = first; i < model->nv(); ++i) {
      EXPECT_NEAR(q_up[i + off], model->qMax()[i + off], 1e-12) << robot << " " << model->jointNameOfV(i);
      EXPECT_NEAR(q_lo[i + off], model->qMin()[i + off], 1e-12);
      EXPECT_LE(jl.lowerBound()[i], 0.0);
      EXPECT_GE(jl.upperBound()[i], 0.0);
    }
    cv::JointLimits half(model, dt, 0.5);
    half.update();
    EXPECT_LT((half.upperBound().tail(model->nv() - first) - 0.5 * jl.upperBound().tail(model->nv() - first)).norm(),
              1e-12);
    EXPECT_THROW(cv::JointLimits(model, 0.0), std::invalid_argument);
  }
}

TEST(VelocityConstraints, VelocityLimitsAreTheUrdfOnes) {
  auto model = coman();
  setState(*model, mot::testing::randomConfiguration(*model, *std::make_unique<std::mt19937>(21)));
  cv::VelocityLimits vl(model, 0.5);
  vl.update();
  EXPECT_EQ(vl.upperBound(), 0.5 * model->vMax());
  EXPECT_EQ(vl.lowerBound(), -0.5 * model->vMax());
  EXPECT_EQ(vl.upperBound()[0], kInf);
  EXPECT_GT(vl.upperBound()[6], 0.0);
}

TEST(VelocityConstraints, CartesianAndComVelocityRows) {
  auto model = coman();
  std::mt19937 rng(22);
  const VectorXd q = mot::testing::randomConfiguration(*model, rng);
  setState(*model, q);
  model::Vector6d lim;
  lim << 0.1, 0.2, 0.3, 1, 2, 3;
  cv::CartesianVelocity cvel(model, "l_wrist", lim, "Waist", "wrist_vel");
  cvel.update();
  MatrixXd J(6, model->nv());
  model->getRelativeJacobian(model->linkId("l_wrist"), model->linkId("Waist"), J);
  EXPECT_EQ(cvel.A(), J);
  EXPECT_EQ(cvel.upperA(), VectorXd(lim));
  EXPECT_EQ(cvel.lowerA(), VectorXd(-lim));
  cv::CoMVelocity comv(model, Eigen::Vector3d(0.1, 0.1, 0.05));
  comv.update();
  MatrixXd Jc(3, model->nv());
  model->getCOMJacobian(Jc);
  EXPECT_EQ(comv.A(), Jc);
  EXPECT_EQ(comv.upperA(), Eigen::Vector3d(0.1, 0.1, 0.05));
}

TEST(VelocityConstraints, CartesianPositionStopsOnThePlane) {
  auto model = panda();
  std::mt19937 rng(23);
  const VectorXd q = mot::testing::randomConfiguration(*model, rng);
  setState(*model, q);
  const int link = model->linkId("panda_link8");
  Eigen::Isometry3d T;
  model->getPose(link, T);
  // Plane x ≤ p_x + 0.01; a task pushing +x at 10 m/s is stopped on it after one step of dt.
  const double dt = 0.01;
  MatrixXd N(1, 3);
  N << 1, 0, 0;
  VectorXd d(1);
  d << T.translation().x() + 0.01;
  auto plane = std::make_shared<cv::CartesianPosition>(model, "panda_link8", N, d, dt, "world", 1.0, "plane");
  plane->update();
  MatrixXd J(6, model->nv());
  model->getJacobian(link, J);
  EXPECT_LT((plane->A() - N * J.topRows(3)).norm(), 1e-12);
  EXPECT_NEAR(plane->upperA()[0], 0.01 / dt, 1e-12);
  EXPECT_EQ(plane->lowerA()[0], -kInf);

  // CoM variant.
  Eigen::Vector3d c;
  model->getCOM(c);
  VectorXd dc(1);
  dc << c.x() + 0.02;
  cv::CartesianPosition com_plane(model, cv::CartesianPosition::CoM{}, N, dc, dt, 0.5, "com_plane");
  com_plane.update();
  EXPECT_NEAR(com_plane.upperA()[0], 0.5 * 0.02 / dt, 1e-12);
}

TEST(VelocityConstraints, ConvexHullOfTheFeetKeepsTheCoMInside) {
  auto model = coman();
  VectorXd q(model->nq());
  model->neutral(q);
  setState(*model, q);
  const std::vector<std::string> corners = {"l_foot_upper_right_link", "l_foot_upper_left_link",
                                            "l_foot_lower_right_link", "l_foot_lower_left_link",
                                            "r_foot_upper_right_link", "r_foot_upper_left_link",
                                            "r_foot_lower_right_link", "r_foot_lower_left_link"};
  const double dt = 0.01, margin = 0.01;
  auto hull = std::make_shared<cv::ConvexHull>(model, corners, dt, margin);
  hull->update();
  ASSERT_GE(hull->hullSize(), 4);
  EXPECT_EQ(hull->rows(), 8);
  // Every corner is inside or on the (unshrunk) hull, the CoM strictly inside the shrunk one.
  Eigen::Vector3d c;
  model->getCOM(c);
  for (int e = 0; e < hull->rows(); ++e) {
    if (hull->upperA()[e] == kInf) continue;
    EXPECT_GT(hull->upperA()[e], 0.0) << "CoM inside edge " << e;
  }
  // A CoM task pulling the CoM 1 m forward: the constrained step ends on the shrunk edge.
  auto com = std::make_shared<tasks::velocity::CoM>(model);
  com->setLambda(1.0 / dt);
  com->setReference(c + Eigen::Vector3d(1.0, 0, 0));
  auto reg = std::make_shared<tasks::velocity::MinimumVelocity>(model);
  reg->setWeight(1e-6);
  stack::AutoStack as((com + reg) << hull);
  const VectorXd v = mot::testing::solveLevel(as.problem(), 0);
  EXPECT_LT(hull->violation(v), 1e-6);
  MatrixXd Jc(3, model->nv());
  model->getCOMJacobian(Jc);
  const Eigen::Vector3d c_next = c + Jc * v * dt;
  double max_x = -kInf;
  for (int i = 0; i < hull->hullSize(); ++i) max_x = std::max(max_x, hull->hull()[static_cast<std::size_t>(i)].x());
  EXPECT_NEAR(c_next.x(), max_x - margin, 1e-4);
  EXPECT_GT(c_next.x(), c.x() + 0.01);
}

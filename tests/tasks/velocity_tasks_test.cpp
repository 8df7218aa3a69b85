// Velocity tasks on real robots: every A equals the finite-difference derivative of the task's quantity,
// b vanishes at the reference, and b = λ·error away from it.
#include <gtest/gtest.h>

#include <type_traits>

#include <random>

#include "common/finite_difference.h"
#include "common/test_utils.h"
#include "tasks/stack_helpers.h"
#include "mot/tasks/velocity/angular_momentum.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/linear_momentum.h"
#include "mot/tasks/velocity/manipulability.h"
#include "mot/tasks/velocity/minimum_acceleration.h"
#include "mot/tasks/velocity/minimum_effort.h"
#include "mot/tasks/velocity/minimum_velocity.h"
#include "mot/tasks/velocity/postural.h"

using namespace mot;
using mot::tasks::velocity::Cartesian;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

using mot::testing::coman;
using mot::testing::panda;
using mot::testing::setState;

double maxAbs(const MatrixXd& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }

struct CartesianCase {
  const char* robot;
  const char* link;
  const char* base;
  bool offset, body;
};

}  // namespace

class CartesianJacobian : public ::testing::TestWithParam<CartesianCase> {};

TEST_P(CartesianJacobian, MatchesFiniteDifferencesAndVanishesAtReference) {
  const CartesianCase c = GetParam();
  auto model = std::string(c.robot) == "coman" ? coman() : panda();
  std::mt19937 rng(7);
  const Eigen::Vector3d offset = c.offset ? Eigen::Vector3d(0.05, -0.02, 0.1) : Eigen::Vector3d::Zero();
  const int link = model->linkId(c.link);
  const int base = std::string(c.base) == "world" ? -1 : model->linkId(c.base);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    auto task = std::make_shared<Cartesian>(model, c.link, c.base, "cart");
    task->setOffset(offset);
    task->setBodyFrame(c.body);
    task->setLambda(3.0);
    auto pose = [&](const model::ModelInterface& m) {
      Eigen::Isometry3d T;
      if (base < 0)
        m.getPose(link, T);
      else
        m.getPose(link, base, T);
      T.translation() += T.linear() * offset;
      return T;
    };
    MatrixXd J = mot::testing::finiteDifferencePose(*model, q, pose);
    setState(*model, q);
    task->resetReference();
    task->update();
    const Eigen::Isometry3d T = pose(*model);
    if (c.body) {
      J.topRows(3) = T.linear().transpose() * J.topRows(3);
      J.bottomRows(3) = T.linear().transpose() * J.bottomRows(3);
    }
    EXPECT_LT(maxAbs(task->A() - J), 1e-6) << c.link << " wrt " << c.base << " trial " << trial;
    EXPECT_LT(task->b().norm(), 1e-9);  // at the reference
    EXPECT_TRUE(task->pose().isApprox(T, 1e-12));

    // Away from the reference: b = λ [p_ref − p ; log(R_ref Rᵀ)] (rotated into the link frame in body mode).
    const VectorXd q2 = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q2);
    const Eigen::Isometry3d T2 = pose(*model);
    setState(*model, q);
    task->setReference(T2);
    task->update();
    Eigen::Matrix<double, 6, 1> e;
    e << T2.translation() - T.translation(), mot::testing::rotationLog(T2.linear() * T.linear().transpose());
    if (c.body) {
      e.head<3>() = T.linear().transpose() * e.head<3>();
      e.tail<3>() = T.linear().transpose() * e.tail<3>();
    }
    EXPECT_LT((task->b() - 3.0 * e).norm(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, CartesianJacobian,
                         ::testing::Values(CartesianCase{"coman", "l_wrist", "world", false, false},
                                           CartesianCase{"coman", "r_sole", "world", true, false},
                                           CartesianCase{"coman", "l_wrist", "Waist", true, false},
                                           CartesianCase{"coman", "LSoftHand", "DWYTorso", false, true},
                                           CartesianCase{"panda", "panda_link8", "world", false, false},
                                           CartesianCase{"panda", "panda_hand_tcp", "panda_link0", true, true}));

TEST(VelocityTasks, CartesianUnknownLinkThrowsWithSuggestion) {
  auto model = panda();
  setState(*model, VectorXd::Zero(model->nq()));
  try {
    Cartesian(model, "panda_link88", "world", "c");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("panda_link8"), std::string::npos) << e.what();
  }
}

TEST(VelocityTasks, ComMatchesFiniteDifferences) {
  for (const char* robot : {"coman", "panda"}) {
    auto model = std::string(robot) == "coman" ? coman() : panda();
    std::mt19937 rng(8);
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    tasks::velocity::CoM task(model);
    task.setLambda(2.0);
    task.update();
    const MatrixXd J = mot::testing::finiteDifference(*model, q, [](const model::ModelInterface& m) {
      Eigen::Vector3d c;
      m.getCOM(c);
      return VectorXd(c);
    });
    setState(*model, q);
    task.update();
    EXPECT_LT(maxAbs(task.A() - J), 1e-6);
    EXPECT_LT(task.b().norm(), 1e-12);
    const Eigen::Vector3d target(0.1, -0.2, 0.3);
    task.setReference(target, Eigen::Vector3d(0.01, 0, 0));
    task.update();
    Eigen::Vector3d c;
    model->getCOM(c);
    EXPECT_LT((task.b() - (Eigen::Vector3d(0.01, 0, 0) + 2.0 * (target - c))).norm(), 1e-12);
  }
}

TEST(VelocityTasks, PosturalErrorOnTheManifold) {
  for (const char* robot : {"coman", "panda"}) {
    auto model = std::string(robot) == "coman" ? coman() : panda();
    std::mt19937 rng(9);
    const VectorXd q_ref = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q_ref);
    tasks::velocity::Postural task(model);
    task.setLambda(4.0);
    task.update();
    EXPECT_TRUE(task.A().isIdentity(0.0));
    EXPECT_LT(task.b().norm(), 1e-12);  // reference = current q
    // d(error)/dv = −A at the reference (the error is difference(q_ref, q)).
    const MatrixXd D = mot::testing::finiteDifference(*model, q_ref, [&](const model::ModelInterface& m) {
      VectorXd e(m.nv());
      m.difference(q_ref, m.getJointPosition(), e);
      return e;
    });
    EXPECT_LT(maxAbs(D + task.A()), 1e-6);
    // Elsewhere, v = b for 1/λ seconds reaches q_ref (exact on the manifold, floating base included).
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    task.update();
    VectorXd q_end(model->nq());
    model->integrate(q, task.b(), 1.0 / 4.0, q_end);
    VectorXd gap(model->nv());
    model->difference(q_ref, q_end, gap);
    EXPECT_LT(gap.norm(), 1e-9);
    EXPECT_THROW(task.setReference(VectorXd::Zero(model->nv() - 1)), std::invalid_argument);
  }
}

TEST(VelocityTasks, MinimumVelocityAndAcceleration) {
  tasks::velocity::MinimumVelocity mv(4);
  mv.update();
  EXPECT_TRUE(mv.A().isIdentity(0.0));
  EXPECT_TRUE(mv.b().isZero(0.0));
  tasks::velocity::MinimumAcceleration ma(4);
  const VectorXd prev = VectorXd::LinSpaced(4, -1, 1);
  ma.setPreviousSolution(prev);
  ma.update();
  EXPECT_TRUE(ma.A().isIdentity(0.0));
  EXPECT_EQ(ma.b(), prev);
  EXPECT_DOUBLE_EQ(ma.computeCost(prev), 0.0);
  EXPECT_DOUBLE_EQ(ma.computeCost(prev + VectorXd::Ones(4)), 2.0);
}

TEST(VelocityTasks, GazeMatchesFiniteDifferences) {
  auto model = coman();
  std::mt19937 rng(10);
  const int link = model->linkId("gaze");
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 0.2, -0.1).normalized();
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = mot::testing::randomConfiguration(*model, rng);
    setState(*model, q);
    tasks::velocity::Gaze task(model, "gaze", axis);
    const Eigen::Vector3d target(1.5, 0.3, 0.8);
    task.setTarget(target);
    task.setLambda(2.0);
    const MatrixXd D = mot::testing::finiteDifference(*model, q, [&](const model::ModelInterface& m) {
      Eigen::Isometry3d T;
      m.getPose(link, T);
      const Eigen::Vector3d u = target - T.translation();
      return VectorXd(T.linear().transpose() * u / u.norm());
    });
    setState(*model, q);
    task.update();
    EXPECT_LT(maxAbs(task.A() - D), 1e-6);
    // The error is the geodesic from s to the axis: |e| = angle, and e ⟂ s.
    EXPECT_NEAR(task.error().norm(), std::acos(std::clamp(task.direction().dot(axis), -1.0, 1.0)), 1e-12);
    EXPECT_NEAR(task.error().dot(task.direction()), 0.0, 1e-12);
    // Target on the axis: b = 0.
    Eigen::Isometry3d T;
    model->getPose(link, T);
    task.setTarget(T * (2.0 * axis));
    task.update();
    EXPECT_LT(task.b().norm(), 1e-6);
  }
}

TEST(VelocityTasks, MomentumTasksMatchTheModel) {
  auto model = coman();
  std::mt19937 rng(11);
  std::normal_distribution<double> N;
  const VectorXd q = mot::testing::randomConfiguration(*model, rng);
  VectorXd v(model->nv());
  for (int i = 0; i < v.size(); ++i) v[i] = N(rng);
  model->setJointPosition(q);
  model->setJointVelocity(v);
  model->update();
  tasks::velocity::AngularMomentum angular(model);
  tasks::velocity::LinearMomentum linear(model);
  angular.update();
  linear.update();
  model::Vector6d h;
  model->getCentroidalMomentum(h);
  EXPECT_LT((linear.A() * v - h.head<3>()).norm(), 1e-9 * (1 + h.norm()));
  EXPECT_LT((angular.A() * v - h.tail<3>()).norm(), 1e-9 * (1 + h.norm()));
  // Linear momentum = m · d(CoM)/dv.
  const MatrixXd Jc = mot::testing::finiteDifference(*model, q, [](const model::ModelInterface& m) {
    Eigen::Vector3d c;
    m.getCOM(c);
    return VectorXd(c);
  });
  EXPECT_LT(maxAbs(linear.A() - model->getMass() * Jc), 1e-5);
  EXPECT_TRUE(angular.b().isZero(0.0));
  // One task, two parts (momentum.h): the same class, rows named by their world axis.
  EXPECT_EQ(angular.part(), tasks::velocity::Momentum::Part::Angular);
  EXPECT_EQ(linear.part(), tasks::velocity::Momentum::Part::Linear);
  EXPECT_EQ(linear.rowLabel(2), "z");
  angular.setReference(Eigen::Vector3d(1, 2, 3));
  angular.update();
  EXPECT_EQ(angular.b(), Eigen::Vector3d(1, 2, 3));
}

// The finite-difference tasks read the model and never write it: they take it const, and evaluate the
// perturbed configurations on a private clone.
static_assert(std::is_constructible_v<tasks::velocity::MinimumEffort, std::shared_ptr<const model::ModelInterface>>);
static_assert(std::is_constructible_v<tasks::velocity::Manipulability, std::shared_ptr<const model::ModelInterface>,
                                      std::string_view>);

TEST(VelocityTasks, MinimumEffortGradientAndModelUntouched) {
  auto model = coman();
  std::mt19937 rng(12);
  const VectorXd q = mot::testing::randomConfiguration(*model, rng);
  setState(*model, q);
  tasks::velocity::MinimumEffort task(model);
  task.setLambda(0.5);
  task.update();
  // The model reads as before the update.
  EXPECT_EQ(model->getJointPosition(), q);
  Eigen::Isometry3d T0, T1;
  setState(*model, q);
  model->getPose(model->linkId("l_wrist"), T0);
  task.update();
  model->getPose(model->linkId("l_wrist"), T1);
  EXPECT_TRUE(T0.isApprox(T1, 0.0));
  // Not even updated: a configuration set but not yet updated stays so (the model refuses to be read until
  // its owner updates it), and the gradient is the one at the configuration set.
  std::mt19937 rng2(21);
  const VectorXd q2 = mot::testing::randomConfiguration(*model, rng2);
  model->setJointPosition(q2);
  task.update();
  EXPECT_THROW(model->getPose(model->linkId("l_wrist"), T1), std::exception) << "the task updated the model";
  const VectorXd b_stale_model = task.b();
  setState(*model, q2);
  task.update();
  EXPECT_EQ(task.b(), b_stale_model);
  setState(*model, q);
  task.update();
  // Independent gradient (larger step, through the test helper).
  const double f0 = task.effort();
  const MatrixXd G = mot::testing::finiteDifference(
      *model, q, [&](const model::ModelInterface&) { return VectorXd::Constant(1, task.effort()); }, 1e-5);
  setState(*model, q);
  VectorXd expected = -0.5 * G.row(0).transpose();
  expected.head<6>().setZero();  // the floating base is left out
  EXPECT_GT(f0, 0.0);
  EXPECT_LT((task.b() - expected).norm(), 1e-5 * (1 + expected.norm()));
  // A small step along b lowers the effort.
  VectorXd q_next(model->nq());
  model->integrate(q, task.b(), 1e-3, q_next);
  setState(*model, q_next);
  EXPECT_LT(task.effort(), f0);
}

TEST(VelocityTasks, ManipulabilityGradient) {
  auto model = panda();
  std::mt19937 rng(13);
  const VectorXd q = mot::testing::randomConfiguration(*model, rng);
  setState(*model, q);
  tasks::velocity::Manipulability task(model, "panda_link8", "world", "manip");
  task.update();
  const double f0 = task.manipulability();
  const MatrixXd G = mot::testing::finiteDifference(
      *model, q, [&](const model::ModelInterface&) { return VectorXd::Constant(1, task.manipulability()); }, 1e-5);
  setState(*model, q);
  EXPECT_GT(f0, 0.0);
  EXPECT_LT((task.b() - G.row(0).transpose()).norm(), 1e-5 * (1 + G.norm()));
  VectorXd q_next(model->nq());
  model->integrate(q, task.b(), 1e-3, q_next);
  setState(*model, q_next);
  EXPECT_GT(task.manipulability(), f0);
}

// One argument order (README, "Constructors"): the model first, the name last with a default, the link's name
// for a link's task and the type's otherwise.
TEST(VelocityTasks, ConstructorsTakeTheModelFirstAndNameLastWithADefault) {
  auto model = panda();
  setState(*model, VectorXd::Zero(model->nq()));
  EXPECT_EQ(Cartesian(model, "panda_hand").name(), "panda_hand");
  EXPECT_EQ(Cartesian(model, "panda_hand", "panda_link0", "hand").name(), "hand");
  EXPECT_EQ(tasks::velocity::Gaze(model, "panda_hand").name(), "panda_hand");
  EXPECT_EQ(tasks::velocity::Manipulability(model, "panda_hand").name(), "panda_hand");
  EXPECT_EQ(tasks::velocity::CoM(model).name(), "com");
  EXPECT_EQ(tasks::velocity::Postural(model).name(), "postural");
}

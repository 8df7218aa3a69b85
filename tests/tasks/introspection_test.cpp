// What logs, replays and problem files read of tasks and constraints (Task/Constraint introspection): each
// family reports its own error, point, sensor and signals; the composites report their children's; the
// defaults report nothing and refuse what they cannot do.
#include <gtest/gtest.h>

#include <random>

#include "common/test_utils.h"
#include "tasks/stack_helpers.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/torque_limits.h"
#include "mot/force/contacts.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/acceleration/postural.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/sub_task.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/cartesian_admittance.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/joint_admittance.h"
#include "mot/tasks/velocity/minimum_velocity.h"
#include "mot/tasks/velocity/postural.h"

using namespace mot;
using Eigen::Vector3d;
using Eigen::VectorXd;
using mot::testing::coman;
using mot::testing::panda;
using mot::testing::setState;

namespace {

template <class T>
void expectEqual(const Eigen::Ref<const VectorXd>& a, const T& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-14) << what;
}

std::shared_ptr<model::ModelInterface> randomPanda(unsigned seed) {
  auto m = panda();
  std::mt19937 rng(seed);
  setState(*m, mot::testing::randomConfiguration(*m, rng));
  return m;
}

}  // namespace

TEST(Introspection, TrackingTasksReportTheirErrorAndPoint) {
  auto m = randomPanda(3);
  auto cart = std::make_shared<tasks::velocity::Cartesian>(m, "panda_link8", "world", "hand");
  Eigen::Isometry3d T = m->getPose("panda_link8");
  T.translation() += Vector3d(0.1, -0.05, 0.02);
  cart->setReference(T);
  cart->update();
  expectEqual(cart->trackingError(), cart->error(), "Cartesian error");
  auto p = cart->trackedPoint();
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->link, m->linkId("panda_link8"));
  EXPECT_EQ(p->frame, -1);
  expectEqual(p->actual, m->getPose("panda_link8").translation(), "Cartesian point");
  expectEqual(p->reference, T.translation(), "Cartesian reference");

  auto com = std::make_shared<tasks::velocity::CoM>(m);
  Vector3d c;
  m->getCOM(c);
  com->setReference(c + Vector3d(0, 0, 0.1));
  com->update();
  expectEqual(com->trackingError(), com->error(), "CoM error");
  ASSERT_TRUE(com->trackedPoint().has_value());
  EXPECT_EQ(com->trackedPoint()->link, -1);
  expectEqual(com->trackedPoint()->actual, c, "CoM point");

  auto posture = std::make_shared<tasks::velocity::Postural>(m);
  posture->setReference(VectorXd::Zero(m->nq()));
  posture->update();
  expectEqual(posture->trackingError(), posture->error(), "Postural error");
  EXPECT_FALSE(posture->trackedPoint().has_value());

  auto acc = std::make_shared<tasks::acceleration::Cartesian>(m, "panda_link8", "panda_link0", "hand");
  acc->update();
  expectEqual(acc->trackingError(), acc->error(), "acceleration Cartesian error");
  ASSERT_TRUE(acc->trackedPoint().has_value());
  EXPECT_EQ(acc->trackedPoint()->frame, m->linkId("panda_link0"));
  auto acc_posture = std::make_shared<tasks::acceleration::Postural>(m);
  acc_posture->update();
  expectEqual(acc_posture->trackingError(), acc_posture->error(), "acceleration Postural error");
}

TEST(Introspection, TasksWithoutAnErrorReportNothingAndRefuseAPointReference) {
  auto m = randomPanda(4);
  auto reg = std::make_shared<tasks::velocity::MinimumVelocity>(m);
  reg->update();
  EXPECT_EQ(reg->trackingError().size(), 0);
  EXPECT_FALSE(reg->trackedPoint().has_value());
  EXPECT_EQ(reg->sensor().kind, tasks::Sensor::Kind::None);
  EXPECT_TRUE(reg->signalNames().empty());
  EXPECT_FALSE(reg->tiesDynamics());
  EXPECT_EQ(reg->expression([](const tasks::Task& t) { return t.name(); }), reg->name());
  EXPECT_THROW(reg->setPointReference(Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()), std::logic_error);
  EXPECT_THROW(reg->setSensed(VectorXd::Zero(6)), std::logic_error);
  auto posture = std::make_shared<tasks::velocity::Postural>(m);
  EXPECT_THROW(posture->setPointReference(Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()), std::logic_error);
}

// setPointReference(p, v, a) is the family's own setReference with p and v (and a), orientation kept.
TEST(Introspection, PointReferenceEqualsTheTasksOwnReference) {
  auto m = randomPanda(5);
  const Vector3d p(0.3, -0.2, 0.5), v(0.1, 0.0, -0.2), a(1.0, 2.0, -0.5);
  {
    tasks::velocity::Cartesian own(m, "panda_link8", "world", "a"), generic(m, "panda_link8", "world", "b");
    Eigen::Isometry3d T = own.reference();
    T.translation() = p;
    model::Vector6d twist;
    twist << v, Vector3d::Zero();
    own.setReference(T, twist);
    generic.setPointReference(p, v, a);
    own.update();
    generic.update();
    expectEqual(generic.b(), own.b(), "velocity Cartesian b");
  }
  {
    tasks::acceleration::Cartesian own(m, "panda_link8", "world", "a"), generic(m, "panda_link8", "world", "b");
    Eigen::Isometry3d T = own.reference();
    T.translation() = p;
    model::Vector6d twist, acc;
    twist << v, Vector3d::Zero();
    acc << a, Vector3d::Zero();
    own.setReference(T, twist, acc);
    generic.setPointReference(p, v, a);
    own.update();
    generic.update();
    expectEqual(generic.b(), own.b(), "acceleration Cartesian b");
  }
  {
    tasks::velocity::CoM own(m), generic(m);
    own.setReference(p, v);
    generic.setPointReference(p, v, a);
    own.update();
    generic.update();
    expectEqual(generic.b(), own.b(), "velocity CoM b");
  }
  {
    tasks::acceleration::CoM own(m), generic(m);
    own.setReference(p, v, a);
    generic.setPointReference(p, v, a);
    own.update();
    generic.update();
    expectEqual(generic.b(), own.b(), "acceleration CoM b");
  }
}

TEST(Introspection, SubTaskReportsItsRowsAndKeepsThePointOnlyWithAPositionRow) {
  auto m = randomPanda(6);
  auto cart = std::make_shared<tasks::velocity::Cartesian>(m, "panda_link8", "world", "hand");
  Eigen::Isometry3d T = m->getPose("panda_link8");
  T.translation() += Vector3d(0.1, 0.2, -0.1);
  T.linear() = T.linear() * Eigen::AngleAxisd(0.3, Vector3d::UnitX()).toRotationMatrix();
  cart->setReference(T);
  auto position = cart % Rows{2, 0};
  auto orientation = cart % Rows{3, 4, 5};
  position->update();
  orientation->update();
  const VectorXd& e = cart->error();
  expectEqual(position->trackingError(), Eigen::Vector2d(e[2], e[0]), "rows 2, 0");
  expectEqual(orientation->trackingError(), e.tail<3>(), "rows 3–5");
  ASSERT_TRUE(position->trackedPoint().has_value());
  EXPECT_FALSE(orientation->trackedPoint().has_value());
  EXPECT_THROW(orientation->setPointReference(Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()), std::logic_error);
  const Vector3d p(0.4, 0.1, 0.3);
  position->setPointReference(p, Vector3d::Zero(), Vector3d::Zero());
  expectEqual(cart->reference().translation(), p, "reference moved through the SubTask");
  auto label = [](const tasks::Task& t) { return t.name(); };
  EXPECT_EQ(position->expression(label), "hand % [2, 0]");
  // Composites: their children by the label, weights written out.
  auto posture = std::make_shared<tasks::velocity::Postural>(m);
  auto sum = 2.0 * position + posture;
  const std::string expr = sum->expression([](const tasks::Task& t) { return "<" + t.name() + ">"; });
  EXPECT_NE(expr.find('+'), std::string::npos) << expr;
  EXPECT_NE(expr.find("<postural>"), std::string::npos) << expr;
}

TEST(Introspection, AdmittancesDeclareTheirSensorAndTakeItsReading) {
  auto m = coman();
  VectorXd q0(m->nq());
  m->neutral(q0);
  setState(*m, q0);
  tasks::velocity::CartesianAdmittance hand(m, "l_wrist", "l_arm_ft", 1e-3, "world", "hand");
  const tasks::Sensor s = hand.sensor();
  EXPECT_EQ(s.kind, tasks::Sensor::Kind::ForceTorque);
  EXPECT_EQ(s.link, m->linkId("l_arm_ft"));
  EXPECT_EQ(s.link_name, "l_arm_ft");
  model::Vector6d w;
  w << 1, 2, 3, 0.1, 0.2, 0.3;
  hand.setSensed(w);
  expectEqual(hand.measuredWrench(), w, "sensed wrench");
  EXPECT_THROW(hand.setSensed(VectorXd::Zero(5)), std::invalid_argument);
  hand.update();
  ASSERT_EQ(hand.signalNames().size(), 6u);
  VectorXd out(6);
  hand.signals(out);
  expectEqual(out, hand.taskWrench(), "admittance signals");
  expectEqual(hand.trackingError(), hand.error(), "admittance error");

  tasks::velocity::JointAdmittance joints(m, 1e-3, "joints", tasks::velocity::JointAdmittance::Coordinates::All,
                                          tasks::velocity::JointAdmittance::Measurement::ExternalTorque);
  EXPECT_EQ(joints.sensor().kind, tasks::Sensor::Kind::ExternalJointTorque);
  VectorXd tau = VectorXd::Zero(m->nv());
  tau[m->nv() - 1] = 2.0;
  joints.setSensed(tau);
  expectEqual(joints.measuredTorque(), tau, "sensed torque");
  EXPECT_THROW(joints.setSensed(VectorXd::Zero(m->nv() + 1)), std::invalid_argument);
  ASSERT_EQ(joints.signalNames(), std::vector<std::string>{"displacement"});
  joints.update();
  VectorXd d(1);
  joints.signals(d);
  EXPECT_DOUBLE_EQ(d[0], joints.displacement().norm());
}

TEST(Introspection, ConstraintsReportTheirSignalsAndWhetherTheyTieTheDynamics) {
  auto m = randomPanda(7);
  constraints::velocity::TorqueLimits torque(m, 1e-3, 1.0, {"panda_link8"});
  ASSERT_EQ(torque.externalWrenchLinks(), std::vector<std::string>{"panda_link8"});
  model::Vector6d w = model::Vector6d::Zero();
  w[2] = -10;
  torque.setExternalWrench(0, w);
  torque.update();
  ASSERT_EQ(torque.signalNames(), std::vector<std::string>{"load"});
  const VectorXd v = VectorXd::Constant(m->nv(), 0.1);
  VectorXd out(1);
  torque.signals(v, out);
  EXPECT_DOUBLE_EQ(out[0], torque.load(v));
  EXPECT_GT(out[0], 0.0);

  constraints::velocity::JointLimits limits(m, 1e-3);
  EXPECT_TRUE(limits.signalNames().empty());
  EXPECT_TRUE(limits.externalWrenchLinks().empty());
  EXPECT_THROW(limits.setExternalWrench(0, w), std::logic_error);
  EXPECT_FALSE(limits.tiesDynamics());

  // Inverse dynamics: a fixed base's TorqueLimits ties q̈ and τ; a floating base's does not (its base rows
  // are unactuated: DynamicFeasibility does).
  EXPECT_TRUE(constraints::acceleration::TorqueLimits(m).tiesDynamics());
  auto c = coman();
  VectorXd q0(c->nq());
  c->neutral(q0);
  setState(*c, q0);
  EXPECT_FALSE(constraints::acceleration::TorqueLimits(c).tiesDynamics());
  const auto feet = std::make_shared<force::Contacts>(c, std::vector<std::string>{"l_sole", "r_sole"});
  EXPECT_TRUE(tasks::acceleration::DynamicFeasibility(c, feet).tiesDynamics());
}

// Acceleration tasks: each one's J̇v checked by finite differences of its own Jacobian along v (central,
// on random COMAN states), its PD law, and DynamicFeasibility's rows against the model's M, h and J.
#include <gtest/gtest.h>

#include <random>

#include "common/test_utils.h"
#include "mot/force/contacts.h"
#include "mot/tasks/acceleration/angular_momentum.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/contact.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/acceleration/postural.h"

using Eigen::MatrixXd;
using Eigen::VectorXd;
namespace acc = mot::tasks::acceleration;

namespace {

using State = mot::testing::RandomMotion;
State randomState(std::mt19937& rng) { return mot::testing::randomComanMotion(rng); }

// (A(q ⊕ εv) − A(q ⊖ εv)) v / 2ε for a task whose A is its Jacobian: the J̇v of its rows.
VectorXd finiteDifferenceJdotV(State& s, mot::tasks::Task& task) {
  const double eps = 1e-6;
  const VectorXd qp = s.along(eps), qm = s.along(-eps);
  s.model->setJointPosition(qp);
  s.model->update();
  task.update();
  const VectorXd ap = task.A() * s.v;
  s.model->setJointPosition(qm);
  s.model->update();
  task.update();
  const VectorXd am = task.A() * s.v;
  s.model->setJointPosition(s.q);
  s.model->update();
  task.update();
  return (ap - am) / (2 * eps);
}

}  // namespace

TEST(AccelerationTasks, JdotVMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 8; ++trial) {
    State s = randomState(rng);
    auto cart = std::make_shared<acc::Cartesian>(s.model, "LSoftHand", "world", "hand");
    // Relative to a link: the relative J̇v (cartesian.h's formula) against the relative Jacobian's derivative.
    auto relative = std::make_shared<acc::Cartesian>(s.model, "LSoftHand", "DWYTorso", "hand_in_torso");
    auto foot_in_hand = std::make_shared<acc::Cartesian>(s.model, "r_sole", "RSoftHand", "foot_in_hand");
    // A point off the link (frame_feature.h's point terms), relative to a moving link.
    auto tool = std::make_shared<acc::Cartesian>(s.model, "LSoftHand", "DWYTorso", "tool_in_torso");
    tool->setOffset(Eigen::Vector3d(0.03, -0.05, 0.12));
    auto com = std::make_shared<acc::CoM>(s.model);
    auto contact = std::make_shared<acc::Contact>(s.model, "r_sole");
    auto point = std::make_shared<acc::Contact>(s.model, "l_sole", mot::force::ContactType::Point);
    for (mot::tasks::Task* t : std::initializer_list<mot::tasks::Task*>{cart.get(), relative.get(), foot_in_hand.get(), tool.get(), com.get(),
                                                                             contact.get(), point.get()}) {
      // With K_p = K_d = 0 and no feed-forward, b = −J̇v.
      if (auto* a = dynamic_cast<acc::AccelerationTask*>(t)) a->setGains(0.0, 0.0);
      t->update();
      const VectorXd b = t->b();
      const VectorXd fd = finiteDifferenceJdotV(s, *t);
      EXPECT_LT((b + fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << t->name() << " trial " << trial;
    }
  }
}

TEST(AccelerationTasks, PdLawsAndBlocks) {
  std::mt19937 rng(5);
  State s = randomState(rng);
  acc::Postural posture(s.model);
  EXPECT_EQ(posture.rows(), s.model->nv() - 6);
  ASSERT_EQ(posture.blocks().size(), 1u);
  EXPECT_EQ(posture.blocks()[0].name, "qddot");
  VectorXd q_ref = s.q;
  q_ref[s.model->jointIndexQ("LKneeSag")] += 0.1;
  posture.setReference(q_ref);
  posture.setGains(50.0, 3.0);
  posture.update();
  const int knee = s.model->jointIndexV("LKneeSag") - 6;
  EXPECT_NEAR(posture.b()[knee], 50.0 * 0.1 - 3.0 * s.v[knee + 6], 1e-9);
  EXPECT_NEAR(acc::CoM(s.model).kd(), 20.0, 1e-12);  // K_d = 2 √K_p by default
  mot::testing::expectInvalidArgument([&] { posture.setGains(-1.0); }, "gains");

  acc::CoM com(s.model);
  com.setGains(0.0, 0.0);
  com.setReference(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 2, 3));
  com.update();
  Eigen::Vector3d jdv;
  s.model->getCOMJdotTimesV(jdv);
  EXPECT_LT((com.b() - (Eigen::Vector3d(1, 2, 3) - jdv)).norm(), 1e-12);
}

TEST(AccelerationTasks, CartesianRelativeToABaseLink) {
  std::mt19937 rng(11);
  State s = randomState(rng);
  acc::Cartesian hand(s.model, "LSoftHand", "DWYTorso", "hand");
  EXPECT_EQ(hand.baseLink(), s.model->linkId("DWYTorso"));
  // The pose is the base-frame one, and the reference starts there: e = 0.
  const Eigen::Isometry3d expected = s.model->getPose("DWYTorso").inverse() * s.model->getPose("LSoftHand");
  EXPECT_LT((hand.pose().matrix() - expected.matrix()).norm(), 1e-12);
  // The twist term: K_p = 0, K_d = 1, so b = −J_rel v − J̇_rel v; J_rel v is the model's relative twist.
  hand.setGains(0.0, 1.0);
  hand.update();
  EXPECT_LT(hand.error().norm(), 1e-12);
  mot::model::Vector6d twist, jdv;
  s.model->getRelativeTwist(hand.link(), hand.baseLink(), twist);
  hand.setGains(0.0, 0.0);
  hand.update();
  jdv = -hand.b();
  hand.setGains(0.0, 1.0);
  hand.update();
  EXPECT_LT((hand.b() + twist + jdv).norm(), 1e-9 * std::max(1.0, twist.norm()));
  EXPECT_LT((hand.A() * s.v - twist).norm(), 1e-9 * std::max(1.0, twist.norm()));
  // The PD law on a base-frame offset of the reference: δ = 2 cm along the torso's x, at rest.
  s.model->setJointVelocity(VectorXd::Zero(s.model->nv()));
  s.model->update();
  Eigen::Isometry3d ref = hand.pose();
  ref.translation() += Eigen::Vector3d(0.02, 0, 0);
  hand.setReference(ref);
  hand.setGains(100.0, 20.0);
  hand.update();
  mot::model::Vector6d want = mot::model::Vector6d::Zero();
  want[0] = 100.0 * 0.02;
  EXPECT_LT((hand.b() - want).norm(), 1e-9);
  // Moving the whole robot (its floating base) changes nothing relative to the torso.
  VectorXd v = VectorXd::Zero(s.model->nv());
  v.head<6>() << 0.3, -0.2, 0.1, 0.4, 0.5, -0.6;
  EXPECT_LT((hand.A() * v).norm(), 1e-12);
  mot::testing::expectInvalidArgument([&] { acc::Cartesian(s.model, "LSoftHand", "DWYTorsoo", "bad"); }, "DWYTorso");
}

TEST(AccelerationTasks, DynamicFeasibilityIsTheBaseRowsOfTheEquationsOfMotion) {
  std::mt19937 rng(9);
  State s = randomState(rng);
  const auto contacts_owner = std::make_shared<mot::force::Contacts>(s.model, std::vector<std::string>{"l_sole", "r_sole"});
  const auto& contacts = *contacts_owner;
  acc::DynamicFeasibility dyn(s.model, contacts_owner);
  dyn.update();
  const int nv = s.model->nv();
  ASSERT_EQ(dyn.n(), nv + 12);
  ASSERT_EQ(dyn.blocks().size(), 3u);
  EXPECT_EQ(dyn.blocks()[1].name, "wrench:l_sole");
  std::normal_distribution<double> n(0.0, 1.0);
  VectorXd x(nv + 12);
  for (auto& e : x) e = 10 * n(rng);
  MatrixXd M(nv, nv), J(6, nv);
  VectorXd h(nv);
  s.model->getInertiaMatrix(M);
  s.model->getNonlinearTerms(h);
  VectorXd f = M * x.head(nv) + h;
  for (int i = 0; i < 2; ++i) {
    s.model->getJacobian(contacts.linkId(i), J);
    f -= J.transpose() * x.segment(nv + 6 * i, 6);
  }
  // A x − b = (M q̈ + h − Σ Jᵀw)_base.
  EXPECT_LT((dyn.A() * x - dyn.b() - f.head<6>()).norm(), 1e-9 * std::max(1.0, f.norm()));
}

TEST(AccelerationTasks, AngularMomentumRateIsTheDerivativeOfTheMomentum) {
  // L̇ = A_G q̈ + Ȧ_G v: integrate the model along (v, q̈) and difference L = A_G v (an independent, coarser
  // difference than the task's own, through the model's centroidal momentum).
  std::mt19937 rng(11);
  for (int trial = 0; trial < 4; ++trial) {
    State s = randomState(rng);
    acc::AngularMomentum task(s.model);
    task.setGains(0.0, 0.0);
    task.update();
    std::normal_distribution<double> n(0.0, 1.0);
    VectorXd qdd(s.model->nv());
    for (auto& e : qdd) e = n(rng);
    const double h = 1e-5;
    auto momentum = [&](double t) {
      VectorXd q(s.model->nq());
      s.model->integrate(s.q, s.v, t, q);  // q(t) ≈ q ⊕ v t (+ O(t²), whose effect on L is O(t²))
      s.model->setJointPosition(q);
      s.model->setJointVelocity(s.v + qdd * t);
      s.model->update();
      mot::model::Vector6d hg;
      s.model->getCentroidalMomentum(hg);
      return Eigen::Vector3d(hg.tail<3>());
    };
    const Eigen::Vector3d rate = (momentum(h) - momentum(-h)) / (2 * h);
    s.model->setJointPosition(s.q);
    s.model->setJointVelocity(s.v);
    s.model->update();
    const Eigen::Vector3d predicted = task.A() * qdd - task.b();  // b = −Ȧv with the gains at 0
    EXPECT_LT((predicted - rate).norm(), 1e-4 * std::max(1.0, rate.norm())) << "trial " << trial;
    EXPECT_EQ(s.model->getJointPosition(), s.q);  // the task's differences ran on its own copy
  }
}

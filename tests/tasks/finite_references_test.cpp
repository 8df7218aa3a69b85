// Every reference setter of the CoM, Cartesian, momentum and gaze tasks (all families) refuses NaN and ±∞ by
// the task's name and the reference's, and keeps its last good reference: a NaN used to reach the solve,
// which could only answer InvalidProblem with no culprit.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "mot/force/contacts.h"
#include "mot/tasks/acceleration/angular_momentum.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/velocity/angular_momentum.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/linear_momentum.h"
#include "tasks/stack_helpers.h"

using Eigen::Vector3d;
using Vector6d = mot::model::Vector6d;

namespace {

void expectRefused(const std::function<void()>& call, const std::string& who, const std::string& what) {
  try {
    call();
    ADD_FAILURE() << who << ": " << what << " accepted";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(who), std::string::npos) << m;
    EXPECT_NE(m.find(what + " is not finite"), std::string::npos) << m;
  }
}

}  // namespace

TEST(FiniteReferences, EveryFamilyRefusesNanAndInfinityByName) {
  auto model = mot::testing::coman();
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  mot::testing::setState(*model, q);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -1e308 * 10}) {
    const Vector3d p(0.1, bad, 0.3), ok(0.1, 0.2, 0.3);
    Vector6d w = Vector6d::Zero();
    w[4] = bad;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = p;

    mot::tasks::velocity::CoM vcom(model, "vcom");
    expectRefused([&] { vcom.setReference(p); }, "velocity::CoM 'vcom'", "the position reference");
    expectRefused([&] { vcom.setReference(ok, p); }, "velocity::CoM 'vcom'", "the velocity reference");
    EXPECT_TRUE(vcom.reference().allFinite());

    mot::tasks::acceleration::CoM acom(model, "acom");
    expectRefused([&] { acom.setReference(p); }, "acceleration::CoM 'acom'", "the position reference");
    expectRefused([&] { acom.setReference(ok, ok, p); }, "acceleration::CoM 'acom'", "the acceleration reference");

    auto contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
    mot::tasks::force::CoM fcom(contacts, "fcom");
    expectRefused([&] { fcom.setReference(ok, p); }, "force::CoM 'fcom'", "the velocity reference");
    expectRefused([&] { fcom.setAccelerationReference(p); }, "force::CoM 'fcom'", "the acceleration reference");
    expectRefused([&] { fcom.setAngularMomentumRateReference(p); }, "force::CoM 'fcom'",
                  "the angular momentum rate reference");

    mot::tasks::velocity::Cartesian vcart(model, "l_wrist", "world", "vhand");
    expectRefused([&] { vcart.setReference(T); }, "velocity::Cartesian 'vhand'", "the pose reference");
    expectRefused([&] { vcart.setReference(Eigen::Isometry3d::Identity(), w); }, "velocity::Cartesian 'vhand'",
                  "the twist reference");
    mot::tasks::acceleration::Cartesian acart(model, "l_wrist", "world", "ahand");
    expectRefused([&] { acart.setReference(T); }, "acceleration::Cartesian 'ahand'", "the pose reference");
    expectRefused([&] { acart.setReference(Eigen::Isometry3d::Identity(), Vector6d::Zero(), w); },
                  "acceleration::Cartesian 'ahand'", "the acceleration reference");

    mot::tasks::velocity::AngularMomentum vL(model, "vL");
    expectRefused([&] { vL.setReference(p); }, "velocity::AngularMomentum 'vL'", "the reference");
    mot::tasks::acceleration::AngularMomentum aL(model, "aL");
    expectRefused([&] { aL.setReference(ok, p); }, "acceleration::AngularMomentum 'aL'", "the rate reference");
    mot::tasks::velocity::LinearMomentum vP(model, "vP");
    expectRefused([&] { vP.setReference(p); }, "velocity::LinearMomentum 'vP'", "the reference");
    mot::tasks::velocity::Gaze gaze(model, "l_wrist", Eigen::Vector3d::UnitX(), "look");
    expectRefused([&] { gaze.setTarget(p); }, "velocity::Gaze 'look'", "the target");
  }
}

// Lifetimes (mot/common/shared_ref.h): tasks, constraints, Contacts and InverseDynamics share the ownership
// of the model and Contacts they reference. A stack keeps working after the caller dropped its model and
// contacts; everything is freed once the last user goes (no cycle); a model or Contacts that no
// std::shared_ptr owns does not compile, and a null one is refused by name at construction.
#include <gtest/gtest.h>

#include <type_traits>

#include "common/test_utils.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/force/contacts.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/layout.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/contact.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/force/wrenches.h"
#include "mot/tasks/velocity/com.h"

namespace acc = mot::tasks::acceleration;

TEST(Lifetimes, AStackOutlivesTheCallersModelAndContacts) {
  std::weak_ptr<mot::model::ModelInterface> model_alive;
  std::weak_ptr<mot::force::Contacts> contacts_alive;
  std::unique_ptr<mot::stack::AutoStack> stack;
  std::shared_ptr<acc::CoM> com;
  Eigen::VectorXd before;
  {
    auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
    Eigen::VectorXd q(model->nq());
    model->neutral(q);
    model->setJointPosition(q);
    model->update();
    auto contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
    model_alive = model;
    contacts_alive = contacts;
    const auto x = mot::stack::Layout::inverseDynamics(*model, *contacts);
    com = std::make_shared<acc::CoM>(model);
    auto dynamics = std::make_shared<mot::constraints::TaskToConstraint>(
        std::make_shared<acc::DynamicFeasibility>(model, contacts));
    stack = std::make_unique<mot::stack::AutoStack>(
        (x(std::make_shared<acc::Contact>(model, "l_sole")) + x(std::make_shared<acc::Contact>(model, "r_sole"))) /
            (x(com) + x(std::make_shared<mot::tasks::force::Regularization>(contacts, 1e-4))) << x(dynamics) <<
        x(std::make_shared<mot::constraints::force::FrictionCones>(contacts, 0.8)));
    stack->update();
    ASSERT_EQ(mot::solvers::Ihqp(stack->problem()).solve(stack->problem(), before), mot::solvers::Status::Optimal);
  }  // the caller's model and contacts go out of scope here
  ASSERT_FALSE(model_alive.expired());
  ASSERT_FALSE(contacts_alive.expired());
  stack->update();
  Eigen::VectorXd after;
  ASSERT_EQ(mot::solvers::Ihqp(stack->problem()).solve(stack->problem(), after), mot::solvers::Status::Optimal);
  EXPECT_EQ(after, before);  // the same model and contacts behind the stack
  EXPECT_GT(after.tail(12).norm(), 100.0);  // wrenches that carry the robot
  stack.reset();
  EXPECT_FALSE(model_alive.expired());  // the CoM task still holds it
  com.reset();
  EXPECT_TRUE(contacts_alive.expired());  // and nothing else: no cycle keeps them
  EXPECT_TRUE(model_alive.expired());
}

// Ownership is in the types (mot::SharedRef): what no std::shared_ptr owns does not compile.
static_assert(!std::is_constructible_v<mot::tasks::velocity::CoM, const mot::model::ModelInterface&>);
static_assert(!std::is_constructible_v<mot::tasks::velocity::CoM, mot::model::ModelInterface&>);
static_assert(!std::is_constructible_v<mot::tasks::velocity::CoM, const std::unique_ptr<mot::model::ModelInterface>&>);
static_assert(!std::is_constructible_v<mot::force::Contacts, const mot::model::ModelInterface&, std::vector<std::string>>);
static_assert(!std::is_constructible_v<mot::dynamics::InverseDynamics, const mot::model::ModelInterface&>);
static_assert(!std::is_constructible_v<mot::constraints::force::FrictionCones, const mot::force::Contacts&, double>);
static_assert(std::is_constructible_v<mot::tasks::velocity::CoM, std::shared_ptr<mot::model::ModelInterface>>);
static_assert(std::is_constructible_v<mot::constraints::force::FrictionCones, std::shared_ptr<mot::force::Contacts>, double>);

TEST(Lifetimes, ANullModelOrContactsIsRefusedByName) {
  const std::shared_ptr<mot::model::ModelInterface> none;
  mot::testing::expectInvalidArgument([&] { mot::tasks::velocity::CoM com(none); }, "a null std::shared_ptr");
  mot::testing::expectInvalidArgument([&] { mot::force::Contacts c(none, {"l_sole"}); }, "model or Contacts");
  mot::testing::expectInvalidArgument([&] { mot::dynamics::InverseDynamics id(none); }, "a null std::shared_ptr");
  mot::testing::expectInvalidArgument(
      [&] { mot::constraints::force::FrictionCones cones(std::shared_ptr<mot::force::Contacts>(), 0.5); },
      "a null std::shared_ptr");
  // A clone is owned like loadModel's model, so tasks take it.
  auto model = mot::model::loadModel(mot::testing::modelPath("coman/coman_floating_base.urdf"));
  EXPECT_NO_THROW(mot::tasks::velocity::CoM com(model->clone()));
}

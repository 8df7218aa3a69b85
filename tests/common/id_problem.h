#pragma once
// An inverse-dynamics problem on COMAN (floating base, 35 + 12 variables), shared by the dynamics tests,
// the allocation test, the simulator test and the benchmark:
//
//     x = [ qddot (35) ; wrench:l_sole (6) ; wrench:r_sole (6) ]
//     level 0: the two soles' Contact tasks (J q̈ + J̇ v = 0)
//     level 1: CoM (acceleration)
//     level 2: Postural (joints) + wrench regularisation
//     global:  DynamicFeasibility (equality), TorqueLimits, FrictionCones (μ), CoP (the sim's foot boxes)
#include <memory>

#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/force/cop.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/layout.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/contact.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/acceleration/postural.h"
#include "mot/tasks/force/wrenches.h"

namespace mot::testing {

struct IdProblem {
  struct Options {
    double mu = 0.8;
    bool cones = true;
    mot::constraints::force::ConeLinearization cone = mot::constraints::force::ConeLinearization::Inscribed;
    /// Foot box (m, the sole frame centred): the CoP rectangle.
    double foot_x = 0.2, foot_y = 0.1;
    double com_kp = 100.0, posture_kp = 100.0;
  };

  std::unique_ptr<mot::model::ModelInterface> model;
  std::unique_ptr<mot::force::Contacts> contacts;
  mot::stack::Layout layout;
  std::shared_ptr<mot::tasks::acceleration::Contact> left, right;
  std::shared_ptr<mot::tasks::acceleration::Com> com;
  std::shared_ptr<mot::tasks::acceleration::Postural> posture;
  std::shared_ptr<mot::tasks::acceleration::DynamicFeasibility> dynamics;
  std::shared_ptr<mot::constraints::acceleration::TorqueLimits> torque_limits;
  std::shared_ptr<mot::constraints::force::FrictionCones> cones;
  std::shared_ptr<mot::constraints::force::CoP> cop;
  std::unique_ptr<mot::stack::AutoStack> stack;

  /// COMAN at q0 (size nq; empty: the standing pose standingPose()), v = 0.
  explicit IdProblem(const Options& options, const Eigen::VectorXd& q0 = {});
  IdProblem() : IdProblem(Options()) {}

  /// The founding paper's two rocks: the neutral pose with the ankle rolls at ±45° (TwoRocksProblem).
  static Eigen::VectorXd rocksPose(const mot::model::ModelInterface& model);
  /// Knees and hips slightly bent, the soles level; base at the origin.
  static Eigen::VectorXd standingPose(const mot::model::ModelInterface& model);
  /// The simulator for it: torque motors, the soles as contact links with foot boxes of the CoP's size.
  static mot::sim::Options torqueSimOptions();
  /// λ small: forces are hundreds of newtons (as TwoRocksProblem).
  static mot::solvers::IhqpOptions solverOptions();
};

}  // namespace mot::testing

#pragma once
// An inverse-dynamics problem on COMAN (floating base, 35 + 12 variables), shared by the dynamics tests,
// the allocation test, the simulator test and the benchmark:
//
//     x = [ qddot (35) ; wrench:l_sole (6) ; wrench:r_sole (6) ]
//     level 0: the two soles' Contact tasks (J q̈ + J̇ v = 0) [+ the pelvis upright]
//     level 1: CoM (acceleration) [on the base and the legs only]
//     level 2: Postural (joints) + wrench regularisation
//     global:  DynamicFeasibility (equality) [, JointLimits], TorqueLimits, CoP (the sim's foot boxes),
//              FrictionCones (μ)
// The bracketed parts are the squat's (Options::squat(), examples/torque_squat.yaml): a CoM asked lower than
// the legs reach, with the knees at their limit, is then not chased by folding the waist, pitching the
// pelvis or swinging the arms.
#include <memory>

#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/force/cop.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/layout.h"
#include "mot/tasks/acceleration/cartesian.h"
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
    /// The pelvis's orientation (Cartesian on "Waist", rows 3..5, gain com_kp) at level 0 with the soles.
    bool upright = false;
    /// The CoM task may use the floating base and the legs' joints only (disabled_joints: waist and arms).
    bool com_legs_only = false;
    /// > 0: acceleration::JointLimits (viable at this a_max, rad/s², period 1 ms) after the dynamics.
    double joint_limits_a_max = 0.0;
    /// JointLimits this far inside the URDF's limits (rad): MuJoCo's soft limit is then not touched.
    double joint_limits_margin = 0.0;

    /// The squat's stack: upright, CoM on the legs, JointLimits at 20 rad/s², 5 mrad inside the URDF's
    /// (examples/torque_squat.yaml).
    static Options squat() {
      Options o;
      o.upright = true;
      o.com_legs_only = true;
      o.joint_limits_a_max = 20.0;
      o.joint_limits_margin = 0.005;
      return o;
    }
  };

  std::shared_ptr<mot::model::ModelInterface> model;
  std::shared_ptr<mot::force::Contacts> contacts;
  mot::stack::Layout layout;
  std::shared_ptr<mot::tasks::acceleration::Contact> left, right;
  std::shared_ptr<mot::tasks::acceleration::CoM> com;
  std::shared_ptr<mot::tasks::acceleration::Cartesian> pelvis;  ///< only with Options::upright
  std::shared_ptr<mot::tasks::acceleration::Postural> posture;
  std::shared_ptr<mot::tasks::acceleration::DynamicFeasibility> dynamics;
  std::shared_ptr<mot::constraints::acceleration::JointLimits> joint_limits;  ///< only with joint_limits_a_max > 0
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

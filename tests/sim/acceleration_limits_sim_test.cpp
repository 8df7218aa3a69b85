// Joint and velocity limits at acceleration level, in closed loop: a torque-controlled Panda in MuJoCo whose
// posture task pulls joint 4 past its upper limit. With acceleration::JointLimits (viability) the measured
// joint stops at the limit; without, the same controller drives it into the limit at 3 times its velocity
// limit, where only the simulator's joint range (MuJoCo's soft stop: the robot's mechanical end stop) stops
// it, past the limit (measured in the same test).
// The guarantee holds for the motion the controller commands: a simulated robot whose motors add reflected
// inertia the control model lacks (MuJoCo armature) brakes less than commanded and overshoots (measured).
#include <gtest/gtest.h>

#include "common/test_utils.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/acceleration/velocity_limits.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/layout.h"
#include "mot/stack/stack.h"
#include "mot/tasks/acceleration/postural.h"

using Eigen::VectorXd;
namespace acc = mot::tasks::acceleration;

namespace {

struct Result {
  double overshoot = -1e9;   // max over the run of q4 − q4_max (rad)
  double speed = 0;          // max over joints and cycles of |v| / v_max
  double torque_load = 0;
  int failed = 0;
};

Result run(bool limits, double armature = 0.0) {
  const std::string urdf = mot::testing::modelPath("panda/panda.urdf");
  auto model = mot::model::loadModel(urdf);
  const VectorXd q0 = 0.5 * (model->qMin() + model->qMax());  // Panda's neutral is past joint 4's limit
  model->setJointPosition(q0);
  model->setJointVelocity(VectorXd::Zero(model->nv()));
  model->update();
  const int j4 = model->jointIndexQ("panda_joint4");
  const double q_max = model->qMax()[j4];
  auto posture = std::make_shared<acc::Postural>(model);
  posture->setGains(100.0);
  VectorXd ref = q0;
  ref[j4] = q_max + 0.5;  // past the limit: only the constraint can stop it
  posture->setReference(ref);
  const mot::stack::Layout x({{"qddot", model->nv()}});
  auto torques = std::make_shared<mot::constraints::acceleration::TorqueLimits>(model);
  auto s = x(posture) << x(torques);
  const double dt = 1e-3;
  auto jl = std::make_shared<mot::constraints::acceleration::JointLimits>(model, dt, 10.0);
  auto vl = std::make_shared<mot::constraints::acceleration::VelocityLimits>(model, dt);
  if (limits) s = s << x(jl) << x(vl);
  mot::stack::AutoStack stack(s);

  mot::sim::Options o;
  o.actuation = mot::sim::Actuation::Torque;
  o.dt = dt;
  o.armature = armature;
  mot::sim::Simulator sim(urdf, {}, o, *model);
  sim.reset(q0);
  mot::dynamics::InverseDynamics id(model);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem());
  VectorXd sol = VectorXd::Zero(model->nv());
  Result r;
  for (int k = 0; k < 3000; ++k) {
    model->setJointPosition(sim.q());
    model->setJointVelocity(sim.v());
    model->update();
    stack.update();
    const auto status = solver.solve(stack.problem(), sol);
    r.failed += status != mot::solvers::Status::Optimal;
    stack.afterSolve(status, sol);
    id.compute(sol, VectorXd());
    sim.setTorque(id.generalizedForces());
    for (int i = 0; i < model->nv(); ++i)
      r.torque_load = std::max(r.torque_load, std::abs(id.generalizedForces()[i]) / model->effortMax()[i]);
    sim.step();
    r.overshoot = std::max(r.overshoot, sim.q()[j4] - q_max);
    for (int i = 0; i < model->nv(); ++i) r.speed = std::max(r.speed, std::abs(sim.v()[i]) / model->vMax()[i]);
  }
  return r;
}

}  // namespace

TEST(AccelerationLimitsSim, TheJointStopsAtItsLimitAndTheSameControllerWithoutOvershoots) {
  const Result with = run(true), without = run(false), heavier = run(true, 0.01);
  std::printf("with limits: q4 − q_max = %.2e rad, max |v|/v_max %.3f, torque load %.3f, failed %d\n", with.overshoot,
              with.speed, with.torque_load, with.failed);
  std::printf("without:     q4 − q_max = %.2e rad, max |v|/v_max %.3f, torque load %.3f\n", without.overshoot,
              without.speed, without.torque_load);
  std::printf("with limits, sim armature 0.01 kg m² the model lacks: q4 − q_max = %.2e rad\n", heavier.overshoot);
  EXPECT_EQ(with.failed, 0);
  EXPECT_LT(with.overshoot, 1e-3);
  EXPECT_GT(with.overshoot, -0.05);  // it does reach the limit
  EXPECT_LT(with.speed, 1.0 + 1e-3);
  EXPECT_GT(without.overshoot, 0.01);  // into the end stop (0.1 rad and more when the physics had no range)
  EXPECT_GT(without.speed, 2.0);
}

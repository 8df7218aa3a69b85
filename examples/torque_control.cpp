// Inverse dynamics on a torque-controlled COMAN in MuJoCo's physics: x = [q̈ ; w_l_sole ; w_r_sole], each
// cycle's torques τ = S (M q̈ + h − Σ Jᵀw) sent to the motors. Four runs, each logged to OUT/torque_<run>.csv
// and summarised on stdout:
//   stand        10 s at rest on flat ground
//   squat        the CoM reference 0.2 m down in 2 s (minimum jerk), held 2 s; torque limits on. Deeper than
//                the legs reach: the knees stop at their limit with the CoM 0.134 m down (the founding
//                paper's squat into the knee limits), the pelvis held upright, the CoM on the legs alone
//   rocks        the founding paper's two rocks (μ 0.5), tilted 0.55 rad (31.5°) rather than the paper's 45°,
//                which puts the ankles 0.17 rad past their ±0.611 rad range (the simulator enforces it):
//                the friction cones keep the feet in place
//   rocks_nocone the same controller without the cones: its wrenches are vertical, and the feet slide
//
//     torque_control OUT [MODELS_DIR]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/force/cop.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/layout.h"
#include "mot/stack/stack.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/contact.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/acceleration/postural.h"
#include "mot/tasks/force/wrenches.h"
#include "mot/tasks/sub_task.h"

namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;
namespace acc = mot::tasks::acceleration;
namespace force = mot::constraints::force;

struct Run {
  std::string name;
  bool rocks = false, cones = true;
  double seconds = 5.0, drop = 0.0;  // CoM drop (m) over the first 2 s
};

int simulate(const Run& run, const std::string& models, const std::string& out) {
  const std::string urdf = models + "/coman/coman_floating_base.urdf";
  auto model = mot::model::loadModel(urdf);
  VectorXd q(model->nq());
  model->neutral(q);
  for (const char* j : {"LHipSag", "RHipSag", "LAnkSag", "RAnkSag"}) q[model->jointIndexQ(j)] = -0.25;
  for (const char* j : {"LKneeSag", "RKneeSag"}) q[model->jointIndexQ(j)] = 0.5;
  if (run.rocks) {
    q[model->jointIndexQ("LAnkLat")] = 0.55;
    q[model->jointIndexQ("RAnkLat")] = -0.55;
  }
  model->setJointPosition(q);
  model->update();

  // The problem: the layout of x, the tasks on their blocks, placed.
  // Shared: the force tasks and constraints keep it (and the model) alive.
  auto contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
  const auto x = mot::stack::Layout::inverseDynamics(*model, *contacts);
  auto left = std::make_shared<acc::Contact>(model, "l_sole");
  auto right = std::make_shared<acc::Contact>(model, "r_sole");
  auto com = std::make_shared<acc::CoM>(model);
  auto posture = std::make_shared<acc::Postural>(model);
  auto wrenches = std::make_shared<mot::tasks::force::Regularization>(contacts, 1e-4);
  auto dynamics = std::make_shared<mot::constraints::TaskToConstraint>(std::make_shared<acc::DynamicFeasibility>(model, contacts));
  auto torques = std::make_shared<mot::constraints::acceleration::TorqueLimits>(model, contacts);
  auto cop = std::make_shared<force::CoP>(contacts, force::Rectangle{-0.1, 0.1, -0.05, 0.05});
  auto cones = std::make_shared<force::FrictionCones>(contacts, run.rocks ? 0.5 : 0.8, force::ConeLinearization::Inscribed);
  // A squat's CoM is asked lower than the legs reach: without what `squat` adds, the CoM task alone at its
  // level folds the waist and pitches the pelvis (a fall). The pelvis's orientation joins the feet; the CoM
  // may use the legs only (not the waist or the arms); JointLimits stops the knees at their limit, 5 mrad
  // inside the URDF's.
  const bool squat = run.drop > 0;
  auto feet = x(left) + x(right);
  if (squat) {
    auto pelvis = std::make_shared<acc::Cartesian>(model, "Waist", "world", "Upright");
    feet = feet + x(std::make_shared<mot::tasks::SubTask>(pelvis, std::vector<int>{3, 4, 5}));
    std::vector<bool> legs(static_cast<std::size_t>(model->nv()), false);
    for (int i = 0; i < 6; ++i) legs[static_cast<std::size_t>(i)] = true;
    for (const char* side : {"L", "R"})
      for (const char* j : {"HipSag", "HipLat", "HipYaw", "KneeSag", "AnkSag", "AnkLat"})
        legs[static_cast<std::size_t>(model->jointIndexV(std::string(side) + j))] = true;
    com->setActiveJointsMask(legs);
  }
  auto s = feet / x(com) / (x(posture) + x(wrenches)) << x(dynamics);
  if (squat) {
    auto limits = std::make_shared<mot::constraints::acceleration::JointLimits>(model, 0.001, 20.0);
    VectorXd lo = model->qMin(), hi = model->qMax();
    lo.tail(model->nq() - 7).array() += 0.005;
    hi.tail(model->nq() - 7).array() -= 0.005;
    limits->setLimits(lo, hi);
    s = s << x(limits);
  }
  s = s << x(torques) << x(cop);
  if (run.cones) s = s << x(cones);
  mot::stack::AutoStack stack(s);

  // The world: flat ground, or a plane under each sole (the rocks), MuJoCo's elliptic cones, no creep.
  mot::sim::Options o;
  o.actuation = mot::sim::Actuation::Torque;
  o.contact_links = {"l_sole", "r_sole"};
  o.foot_size = Eigen::Vector2d(0.2, 0.1);
  o.cone = mot::sim::Cone::Elliptic;
  o.noslip_iterations = 10;
  if (run.rocks) {
    o.friction = 0.5;
    o.world.ground = false;
    for (int i = 0; i < 2; ++i) {
      mot::sim::Plane rock;
      rock.name = contacts->linkName(i) + "_rock";
      model->getPose(contacts->linkId(i), rock.pose);
      rock.friction = 0.5;
      o.world.planes.push_back(rock);
    }
  }
  mot::sim::Simulator sim(urdf, {}, o, *model);
  sim.reset(q);

  mot::dynamics::InverseDynamics id(model, contacts);
  mot::solvers::IhqpOptions options;
  options.regularization = 1e-12;  // forces of hundreds of newtons: keep λ‖x‖² out of their balance
  stack.update();
  mot::solvers::Ihqp solver(stack.problem(), options);
  VectorXd sol = VectorXd::Zero(x.n());
  const int nv = model->nv(), qdd = x.offset("qddot"), w = x.offset("wrench:l_sole");
  Vector3d c0;
  model->getCOM(c0);
  const Vector3d l0 = sim.contactPose(0).translation(), r0 = sim.contactPose(1).translation();
  const Vector3d nl = sim.contactPose(0).linear().col(2), nr = sim.contactPose(1).linear().col(2);
  // Slip: a sole's displacement within its contact plane (the settling into MuJoCo's soft contact is along
  // the normal and is not slip).
  auto slip = [](const Vector3d& d, const Vector3d& n) { return (d - n * n.dot(d)).norm(); };
  std::ofstream csv(out + "/torque_" + run.name + ".csv");
  if (!csv) throw std::runtime_error("cannot write " + out + "/torque_" + run.name + ".csv (does the folder exist?)");
  csv << "t,base_x,base_y,base_z,com_z,com_ref_z,slip_l,slip_r,torque_load,fn_l,ft_l,fn_r,ft_r,status\n";
  double worst_slip = 0, worst_load = 0, worst_com = 0, worst_tilt = 0, diverged = -1, com_z = c0.z();
  int failed = 0;
  const int cycles = static_cast<int>(std::lround(run.seconds / sim.dt()));
  for (int k = 0; k < cycles; ++k) {
    const double t = k * sim.dt(), s01 = std::min(t / 2.0, 1.0);
    const double d = run.drop * (10 * std::pow(s01, 3) - 15 * std::pow(s01, 4) + 6 * std::pow(s01, 5));
    const double dv = t < 2.0 ? run.drop / 2.0 * (30 * s01 * s01 - 60 * std::pow(s01, 3) + 30 * std::pow(s01, 4)) : 0.0;
    const double da = t < 2.0 ? run.drop / 4.0 * (60 * s01 - 180 * s01 * s01 + 120 * std::pow(s01, 3)) : 0.0;
    // sense → update → solve → torques → act
    model->setJointPosition(sim.q());
    model->setJointVelocity(sim.v());
    model->update();
    com->setReference(c0 - Vector3d(0, 0, d), -Vector3d(0, 0, dv), -Vector3d(0, 0, da));
    const auto cycle = stack.step(solver, sol);  // update → solve → afterSolve
    failed += cycle.fallback;
    id.compute(sol.segment(qdd, nv), sol.segment(w, contacts->n()));
    sim.setTorque(id.generalizedForces());
    double load = 0;
    for (int j = 6; j < nv; ++j) load = std::max(load, std::abs(id.generalizedForces()[j]) / model->effortMax()[j]);
    try {
      sim.step();
    } catch (const mot::sim::SimulationError& e) {
      diverged = e.time();
      break;
    }
    Vector3d c;
    model->getCOM(c);
    const double sl = slip(sim.contactPose(0).translation() - l0, nl), sr = slip(sim.contactPose(1).translation() - r0, nr);
    worst_slip = std::max({worst_slip, sl, sr});
    worst_load = std::max(worst_load, load);
    if (t > 0.5 && run.drop == 0) worst_com = std::max(worst_com, std::abs(c.z() - (c0.z() - d)));
    com_z = c.z();
    const Eigen::Quaterniond base(sim.q()[3], sim.q()[4], sim.q()[5], sim.q()[6]);  // q's base is upright
    worst_tilt = std::max(worst_tilt, std::acos(std::clamp(base.normalized().toRotationMatrix()(2, 2), -1.0, 1.0)));
    const auto& wl = sim.contactWrench(0);
    const auto& wr = sim.contactWrench(1);
    csv << t << ',' << sim.q()[0] << ',' << sim.q()[1] << ',' << sim.q()[2] << ',' << c.z() << ',' << c0.z() - d << ','
        << sl << ',' << sr << ',' << load << ',' << wl[2] << ',' << wl.head<2>().norm() << ',' << wr[2] << ','
        << wr.head<2>().norm() << ',' << mot::solvers::toString(cycle.status) << '\n';
    if (sim.q()[2] < q[2] - 0.3) break;  // fallen
  }
  // A squat reports its depth (its reference is out of reach by design), the others their CoM error.
  char com_text[64];
  if (run.drop > 0)
    std::snprintf(com_text, sizeof com_text, "CoM down  %8.3f m", c0.z() - com_z);
  else
    std::snprintf(com_text, sizeof com_text, "CoM error %8.2e m", worst_com);
  std::printf("%-13s %6.1f s  slip %8.2e m  %s  base tilt %8.2e rad  torque load %5.3f  failed solves %d%s\n",
              run.name.c_str(), run.seconds, worst_slip, com_text, worst_tilt, worst_load, failed,
              diverged >= 0 ? ("  (the simulation blew up at t = " + std::to_string(diverged) + " s)").c_str() : "");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: torque_control OUT [MODELS_DIR]\n");
    return 2;
  }
  const std::string out = argv[1], models = argc > 2 ? argv[2] : MOT_MODELS_DIR;
  std::printf("torque-controlled COMAN (inverse dynamics, iHQP, MuJoCo): worst over each run\n");
  for (const Run& r : {Run{"stand", false, true, 10.0, 0.0}, Run{"squat", false, true, 4.0, 0.2},
                       Run{"rocks", true, true, 5.0, 0.0}, Run{"rocks_nocone", true, false, 5.0, 0.0}}) {
    try {
      simulate(r, models, out);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "torque_control: %s: %s\n", r.name.c_str(), e.what());
      return 1;
    }
  }
  return 0;
}

#include "task_factory.h"

#include "mot/io/schema.h"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <limits>

#include "mot/common/names.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/acceleration/velocity_limits.h"
#include "mot/constraints/force/cop.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/normal_torque.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/constraints/velocity/acceleration_limits.h"
#include "mot/constraints/velocity/cartesian_position.h"
#include "mot/constraints/velocity/cartesian_velocity.h"
#include "mot/constraints/velocity/collision_avoidance.h"
#include "mot/constraints/velocity/com_velocity.h"
#include "mot/constraints/velocity/convex_hull.h"
#include "mot/constraints/velocity/jerk_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/self_collision.h"
#include "mot/constraints/velocity/torque_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/tasks/acceleration/angular_momentum.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/contact.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/acceleration/gaze.h"
#include "mot/tasks/acceleration/postural.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/force/wrench.h"
#include "mot/tasks/force/wrenches.h"
#include "mot/tasks/velocity/angular_momentum.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/cartesian_admittance.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/joint_admittance.h"
#include "mot/tasks/velocity/linear_momentum.h"
#include "mot/tasks/velocity/manipulability.h"
#include "mot/tasks/velocity/minimum_acceleration.h"
#include "mot/tasks/velocity/minimum_effort.h"
#include "mot/tasks/velocity/minimum_velocity.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::io::detail {

namespace {

namespace vt = mot::tasks::velocity;
namespace ft = mot::tasks::force;
namespace vc = mot::constraints::velocity;
namespace fc = mot::constraints::force;
namespace at = mot::tasks::acceleration;
namespace ac = mot::constraints::acceleration;

// One registered type: its name in a file, the header with its math, one line of what it is, its own keys
// with their documentation (units, defaults, `required:`), and its builder. The loader checks a file's keys
// against `keys`; problemTypes(), `mot schema`, Python's mot.io.problemTypes() and
// docs/problem_file_types.md are this same list. A new type is one entry in its family's table.
template <class Result>
struct Type {
  std::string name;
  std::string header;
  std::string summary;
  std::vector<KeyDoc> keys;
  std::function<Result(const std::string&, const Reader&, const BuildContext&)> build;
};
using TaskType = Type<tasks::Task::Ptr>;
using ConstraintType = Type<constraints::Constraint::Ptr>;

double dtOf(const Reader& spec, const BuildContext& c) {
  if (spec.has("dt")) {
    const double dt = spec["dt"].number();
    if (!(dt > 0)) spec["dt"].fail("dt must be > 0");
    return dt;
  }
  if (!c.has_dt) spec.fail("needs a control period: give 'dt' here or 'run: {dt: ...}'");
  return c.dt;
}

Eigen::Vector3d vector3(const Reader& r) { return r.vector(3); }

// A per-joint limit: one number for every joint, or {joint: value, ..., default: value} (joints not named
// take `default`, or +∞ = free). The floating base's coordinates are free. Size nv.
Eigen::VectorXd perJoint(const Reader& r, const model::ModelInterface& model) {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd out = Eigen::VectorXd::Constant(model.nv(), inf);
  const int first = model.isFloatingBase() ? 6 : 0;
  if (!r.isMap()) {
    const double x = r.numberOrInfinity();  // .inf: free
    if (!(x > 0)) r.fail("must be > 0");
    out.tail(model.nv() - first).setConstant(x);
    return out;
  }
  if (r.has("default")) {
    const double x = r["default"].numberOrInfinity();
    if (!(x > 0)) r["default"].fail("must be > 0");
    out.tail(model.nv() - first).setConstant(x);
  }
  // A structured binding enters a lambda through an init-capture ([&, &joint = joint]): clang before 16 cannot
  // capture one directly, and the fuzz preset builds with clang 14.
  for (const auto& [joint, value] : r.entries()) {
    if (joint == "default") continue;
    const int iv = attempt(value, [&, &joint = joint] { return model.jointIndexV(joint); });
    if (iv < first) value.fail("the floating base has no joint limits");
    const double x = value.numberOrInfinity();
    if (!(x > 0)) value.fail("must be > 0");
    out[iv] = x;
  }
  return out;
}

std::vector<constraints::Constraint::Ptr> withinOf(const Reader& s, const BuildContext& c) {
  std::vector<constraints::Constraint::Ptr> within;
  if (!s.has("within")) return within;
  const Reader w = s["within"];
  if (!w.isSequence()) w.fail("expected a list of constraint names");
  for (std::size_t i = 0; i < w.size(); ++i) within.push_back(c.earlier_constraint(w[i]));
  return within;
}

// AccelerationLimits or JerkLimits (a BoxWithin): its limits per coordinate, within the named constraints.
template <class Box>
constraints::Constraint::Ptr box(const std::string& name, const Reader& s, const BuildContext& c, const char* key,
                                 const Eigen::VectorXd& limits) {
  const double dt = dtOf(s, c);
  auto within = withinOf(s, c);
  auto k = attempt(s, [&] { return std::make_shared<Box>(c.model, dt, 1.0, within, name); });
  attempt(s[key], [&] {
    k->setLimits(limits);
    return 0;
  });
  return k;
}

// The keys a Cartesian task and its admittance share: offset, body_frame, reference.
// A Cartesian `reference: {position, orientation}`: T with what the file gives replaced (velocity and
// acceleration Cartesian tasks alike).
Eigen::Isometry3d cartesianReference(const Reader& r, Eigen::Isometry3d T) {
  r.checkKeys({"position", "orientation"}, "a Cartesian reference");
  if (r.has("position")) T.translation() = vector3(r["position"]);
  if (r.has("orientation")) {
    const Eigen::VectorXd wxyz = r["orientation"].vector(4);
    if (!(wxyz.norm() > 0)) r["orientation"].fail("the quaternion must be non-zero");
    T.linear() = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
  }
  return T;
}

// Velocity and acceleration Cartesian tasks alike (both on mot/tasks/frame_feature.h).
template <class CartesianTask>
void cartesianKeys(CartesianTask& t, const Reader& s) {
  if (s.has("offset")) {
    t.setOffset(vector3(s["offset"]));
    t.resetReference();  // the reference follows the point, not the link origin
  }
  t.setBodyFrame(s.boolean("body_frame", false));
  if (s.has("reference")) t.setReference(cartesianReference(s["reference"], t.reference()));
}

// Postural's `coordinates` and `reference`, shared with JointAdmittance.
vt::Postural::Coordinates posturalCoordinates(const Reader& s) {
  if (!s.has("coordinates")) return vt::Postural::Coordinates::All;
  const Reader r = s["coordinates"];
  const std::vector<std::string> names = {"all", "joints"};
  const int i = attempt(r, [&] { return findNameOrThrow(r.string(), names, "Postural coordinates"); });
  return i == 1 ? vt::Postural::Coordinates::Joints : vt::Postural::Coordinates::All;
}

// A posture `reference: {joint: value}`: the initial configuration with those joints set (velocity and
// acceleration postures alike).
Eigen::VectorXd postureReference(const Reader& r, const BuildContext& c) {
  r.requireMap("a posture (joint name: value)");
  Eigen::VectorXd q = c.q0;
  for (const auto& [joint, value] : r.entries()) {
    const int iq = attempt(value, [&, &joint = joint] { return c.model->jointIndexQ(joint); });
    q[iq] = value.number();
  }
  return q;
}

void posturalReference(vt::Postural& t, const Reader& s, const BuildContext& c) {
  if (s.has("reference")) t.setReference(postureReference(s["reference"], c));
}

// A TorqueLimits `limits:` (size nv): named joints (or groups, or `default`) take the file's value, the
// others the URDF's effort; every joint must end with one > 0. The floating base's entries are the URDF's.
Eigen::VectorXd torqueLimits(const Reader& r, const BuildContext& c) {
  Eigen::VectorXd limits = jointValues(r, c.model, -1.0);
  for (int i = 0; i < c.model->nv(); ++i)
    if (limits[i] < 0) {
      const double e = c.model->effortMax()[i];
      limits[i] = std::isfinite(e) && e > 0 ? e : -1.0;
    }
  for (int i = c.model->isFloatingBase() ? 6 : 0; i < c.model->nv(); ++i)
    if (!(limits[i] > 0))
      r.fail("joint '" + c.model->jointNameOfV(i) + "' needs a torque limit > 0 (the URDF gives none)");
  return limits;
}

// ---- velocity tasks ----
const std::vector<TaskType>& velocityTasks() {
  static const std::vector<TaskType> types = {
      {"Cartesian", "mot/tasks/velocity/cartesian.h",
       "a link's pose: 6 rows [linear; angular], J v = λ e",
       {{"link", "required: the controlled link"},
        {"base_link", "the frame the pose is taken in (default world)"},
        {"offset", "[3] m: a point on the link instead of its origin (link frame)"},
        {"body_frame", "bool (false): the error and Jacobian in the link's frame"},
        {"reference", "{position: [3], orientation: [w, x, y, z]} in the base frame (default the current pose)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         auto t = attempt(s, [&] { return std::make_shared<vt::Cartesian>(c.model, link, base, name); });
         cartesianKeys(*t, s);
         return t;
       }},
      {"CartesianAdmittance", "mot/tasks/velocity/cartesian_admittance.h",
       "a Cartesian task whose reference gives way to the measured wrench (F/K)",
       {{"link", "required: the controlled link"},
        {"base_link", "the frame the pose is taken in (default world)"},
        {"offset", "[3] m: a point on the link instead of its origin (link frame)"},
        {"body_frame", "bool (false): the error and Jacobian in the link's frame"},
        {"reference", "{position: [3], orientation: [w, x, y, z]} in the base frame (default the current pose)"},
        {"sensor", "required: a force-torque sensor link (the SRDF group force_torque_sensors)"},
        {"compliance", "required: [6] m/(N s), rad/(N m s)"},
        {"stiffness", "[6] N/m, N m/rad (0): the spring back to the reference"},
        {"cutoff", "Hz (10): the wrench's low-pass filter"},
        {"wrench_reference", "[6] N, N m (0): the wrench to hold"},
        {"dt", "s (default run.dt)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         const Reader sensor = s.required("sensor");
         const std::string sensor_link = sensor.link(c.model);
         const double dt = dtOf(s, c);
         auto t = attempt(sensor, [&] {
           return std::make_shared<vt::CartesianAdmittance>(c.model, link, sensor_link, dt, base, name);
         });
         cartesianKeys(*t, s);
         const Reader compliance = s.required("compliance");
         attempt(compliance, [&] {
           t->setCompliance(compliance.vector(6));
           return 0;
         });
         if (s.has("stiffness")) attempt(s["stiffness"], [&] {
             t->setStiffness(s["stiffness"].vector(6));
             return 0;
           });
         if (s.has("cutoff")) attempt(s["cutoff"], [&] {
             t->setCutoffFrequency(s["cutoff"].number());
             return 0;
           });
         if (s.has("wrench_reference")) attempt(s["wrench_reference"], [&] {
             t->setWrenchReference(s["wrench_reference"].vector(6));
             return 0;
           });
         return t;
       }},
      {"CoM", "mot/tasks/velocity/com.h",
       "the centre of mass (3 rows, world)",
       {{"reference", "[3] m, world (default the current CoM)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::CoM>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         return t;
       }},
      {"Postural", "mot/tasks/velocity/postural.h",
       "the joints towards a posture",
       {{"reference", "{joint: value} (rad or m; others: the initial configuration)"},
        {"coordinates", "all | joints (default all: a floating base's 6 rows too, as OpenSoT's)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::Postural>(c.model, name, posturalCoordinates(s));
         posturalReference(*t, s, c);
         return t;
       }},
      {"JointAdmittance", "mot/tasks/velocity/joint_admittance.h",
       "a posture that gives way to the measured joint torques",
       {{"reference", "{joint: value} (rad or m; others: the initial configuration)"},
        {"coordinates", "all | joints (default all: a floating base's 6 rows too, as OpenSoT's)"},
        {"compliance", "required: NUMBER or {joint or SRDF group: value, default: value}, rad/(N m s)"},
        {"stiffness", "as compliance, N m/rad (0)"},
        {"cutoff", "Hz (10): the torque's low-pass filter"},
        {"torque_reference", "[nv] N m (0)"},
        {"measurement", "joint_torque | external_torque (joint_torque)"},
        {"dt", "s (default run.dt)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto measurement = vt::JointAdmittance::Measurement::JointTorque;
         if (s.has("measurement")) {
           const Reader r = s["measurement"];
           const int i = attempt(r, [&] {
             return findNameOrThrow(r.string(), {"joint_torque", "external_torque"}, "JointAdmittance measurement");
           });
           if (i == 1) measurement = vt::JointAdmittance::Measurement::ExternalTorque;
         }
         const double dt = dtOf(s, c);
         auto t = attempt(s, [&] {
           return std::make_shared<vt::JointAdmittance>(c.model, dt, name, posturalCoordinates(s), measurement);
         });
         posturalReference(*t, s, c);
         const int first = c.model->isFloatingBase() ? 6 : 0;
         // Per joint (or SRDF group), with `default`; the floating base's entries stay 0.
         auto joints = [&](const Reader& r) {
           Eigen::VectorXd x = jointValues(r, c.model, 0.0);
           x.head(first).setZero();
           return x;
         };
         const Reader compliance = s.required("compliance");
         const Eigen::VectorXd c_joint = joints(compliance);
         attempt(compliance, [&] {
           t->setCompliance(c_joint);
           return 0;
         });
         if (s.has("stiffness")) {
           const Eigen::VectorXd k_joint = joints(s["stiffness"]);
           attempt(s["stiffness"], [&] {
             t->setStiffness(k_joint);
             return 0;
           });
         }
         if (s.has("cutoff")) attempt(s["cutoff"], [&] {
             t->setCutoffFrequency(s["cutoff"].number());
             return 0;
           });
         if (s.has("torque_reference")) {
           const Eigen::VectorXd tau_ref = s["torque_reference"].vector(c.model->nv());
           attempt(s["torque_reference"], [&] {
             t->setTorqueReference(tau_ref);
             return 0;
           });
         }
         return t;
       }},
      {"Gaze", "mot/tasks/velocity/gaze.h",
       "a link's axis pointed at a target (2 rows)",
       {{"link", "required: the link (a camera)"},
        {"axis", "[3] the link-frame axis (default x)"},
        {"target", "[3] m, world"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const Eigen::Vector3d axis = s.has("axis") ? vector3(s["axis"]) : Eigen::Vector3d::UnitX();
         auto t = attempt(s, [&] { return std::make_shared<vt::Gaze>(c.model, link, axis, name); });
         if (s.has("target")) t->setTarget(vector3(s["target"]));
         return t;
       }},
      {"AngularMomentum", "mot/tasks/velocity/angular_momentum.h",
       "the centroidal angular momentum",
       {{"reference", "[3] N m s (0)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::AngularMomentum>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         return t;
       }},
      {"LinearMomentum", "mot/tasks/velocity/linear_momentum.h",
       "the linear momentum m ċ",
       {{"reference", "[3] N s (0)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::LinearMomentum>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         return t;
       }},
      {"Manipulability", "mot/tasks/velocity/manipulability.h",
       "climbs the gradient of a link's manipulability",
       {{"link", "required: the link"},
        {"base_link", "the frame (default world)"},
        {"step", "the finite-difference step (rad)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         auto t = attempt(s, [&] { return std::make_shared<vt::Manipulability>(c.model, link, base, name); });
         if (s.has("step")) t->setStep(s["step"].number());
         return t;
       }},
      {"MinimumEffort", "mot/tasks/velocity/minimum_effort.h",
       "climbs down the gradient of the gravity torques' effort",
       {{"step", "the finite-difference step (rad)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::MinimumEffort>(c.model, name);
         if (s.has("step")) t->setStep(s["step"].number());
         return t;
       }},
      {"MinimumVelocity", "mot/tasks/velocity/minimum_velocity.h",
       "½‖v‖²",
       {},
       [](const std::string& name, const Reader&, const BuildContext& c) -> tasks::Task::Ptr {
         return std::make_shared<vt::MinimumVelocity>(c.model, name);
       }},
      {"MinimumAcceleration", "mot/tasks/velocity/minimum_acceleration.h",
       "½‖v − v_prev‖²: continues the previous motion",
       {},
       [](const std::string& name, const Reader&, const BuildContext& c) -> tasks::Task::Ptr {
         return std::make_shared<vt::MinimumAcceleration>(c.model, name);
       }},
  };
  return types;
}

// ---- force tasks ----
const std::vector<TaskType>& forceTasks() {
  static const std::vector<TaskType> types = {
      {"CoM", "mot/tasks/force/com.h",
       "the CoM's acceleration from the contact wrenches (Newton-Euler)",
       {{"acceleration_reference", "[3] m/s²"},
        {"reference", "[3] m (default the current CoM)"},
        {"velocity_reference", "[3] m/s"},
        {"kp", "1/s² (0)"},
        {"kd", "1/s (0)"},
        {"angular_momentum_rate", "[3] N m"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<ft::CoM>(c.contacts, name);
         if (s.has("acceleration_reference")) t->setAccelerationReference(vector3(s["acceleration_reference"]));
         if (s.has("reference") || s.has("velocity_reference")) {
           Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
           if (s.has("reference")) p = vector3(s["reference"]);
           else c.model->getCOM(p);
           if (s.has("velocity_reference")) v = vector3(s["velocity_reference"]);
           t->setReference(p, v);
         }
         if (s.has("kp") || s.has("kd")) {
           const Reader at = s.has("kp") ? s["kp"] : s["kd"];
           attempt(at, [&] {
             t->setGains(s.number("kp", 0.0), s.number("kd", 0.0));
             return 0;
           });
         }
         if (s.has("angular_momentum_rate")) t->setAngularMomentumRateReference(vector3(s["angular_momentum_rate"]));
         return t;
       }},
      {"Wrench", "mot/tasks/force/wrench.h",
       "one contact's wrench towards a reference",
       {{"link", "required: a contact link"}, {"reference", "[6 | 3] N, N m (point contacts: 3)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const Reader link = s.required("link");
         auto t = attempt(link, [&] { return std::make_shared<ft::Wrench>(c.contacts, link.string(), name); });
         if (s.has("reference")) t->setReference(s["reference"].vector(c.contacts->wrenchSize()));
         return t;
       }},
      {"Wrenches", "mot/tasks/force/wrenches.h",
       "every contact's wrench towards a reference",
       {{"reference", "[n] the stacked wrenches"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<ft::Wrenches>(c.contacts, name);
         if (s.has("reference")) t->setReference(s["reference"].vector(c.contacts->n()));
         return t;
       }},
      {"Regularization", "mot/tasks/force/wrenches.h",
       "½‖w‖²: the wrenches' tie-breaker (weight 1e-3 unless `weight` is given)",
       {},
       [](const std::string& name, const Reader&, const BuildContext& c) -> tasks::Task::Ptr {
         return std::make_shared<ft::Regularization>(c.contacts, 1e-3, name);
       }},
  };
  return types;
}

// ---- collision constraints' common keys ----
vc::DamperOptions damperOptions(const Reader& s) {
  vc::DamperOptions o;
  o.d_s = s.number("d_s", o.d_s);
  o.d_i = s.number("d_i", o.d_i);
  o.xi = s.number("xi", o.xi);
  o.max_rows = s.integer("max_rows", o.max_rows, 1, 10000);
  attempt(s, [&] {
    vc::checkDamperOptions(o, "collision constraint");
    return 0;
  });
  return o;
}

// `within: [AccelerationLimits, ...]`: the bound constraints (defined earlier in the file) the rows yield to.
void yieldTo(vc::CollisionDamper& damper, const Reader& s, const BuildContext& c) {
  if (!s.has("within")) return;
  const Reader list = s["within"];
  std::vector<constraints::Constraint::Ptr> within;
  for (std::size_t i = 0; i < list.size(); ++i) within.push_back(c.earlier_constraint(list[i]));
  attempt(list, [&] {
    damper.setWithin(within);
    return 0;
  });
}

// The model file's geometry, with the `radius: {link: r}` of the fitted capsules.
std::shared_ptr<collision::RobotGeometry> collisionGeometry(const Reader& s, const BuildContext& c) {
  collision::FitOptions fit;
  if (s.has("radius")) {
    const Reader r = s["radius"];
    r.requireMap("link name: radius (m)");
    for (const auto& [link, value] : r.entries()) fit.radius[link] = value.number();
  }
  return attempt(s.has("radius") ? s["radius"] : s,
                 [&] { return std::make_shared<collision::RobotGeometry>(c.model, c.model_path, fit); });
}

// JointLimits' `margin` (rad or m): limits that far inside the URDF's, at most a quarter of a joint's range
// on each side (a gripper's 4 cm keeps 2 cm). One reading for the velocity and the acceleration JointLimits.
template <class Limits>
void setMarginLimits(Limits& limits, const Reader& r, const model::ModelInterface& model) {
  const double m = r.number();
  if (!(m >= 0) || !std::isfinite(m)) r.fail("margin must be finite and >= 0 (rad or m)");
  Eigen::VectorXd lo = model.qMin(), hi = model.qMax();
  for (Eigen::Index i = model.isFloatingBase() ? 7 : 0; i < lo.size(); ++i) {
    const double mi = std::isfinite(hi[i] - lo[i]) ? std::min(m, 0.25 * (hi[i] - lo[i])) : m;
    lo[i] += mi;
    hi[i] -= mi;
  }
  limits.setLimits(lo, hi);
}

// ---- velocity constraints ----
const std::vector<ConstraintType>& velocityConstraints() {
  static const std::vector<ConstraintType> types = {
      {"JointLimits", "mot/constraints/velocity/joint_limits.h",
       "joint position limits as velocity bounds",
       {{"dt", "s (default run.dt)"},
        {"gain", "(0, 1] (1)"},
        {"a_max", "viability: NUMBER or {joint: value, default: value} (rad/s²)"},
        {"margin", "rad or m inside the URDF limits (0; at most a quarter of a range)"},
        {"bound", "model | command (model): whose position is bounded (see joint_limits.h)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double dt = dtOf(s, c);
         auto k = attempt(s, [&] { return std::make_shared<vc::JointLimits>(c.model, dt, s.number("gain", 1.0), name); });
         if (s.has("a_max")) k->setAccelerationLimits(perJoint(s["a_max"], c.model));
         // Soft limits inside the URDF's: room for a servo's deflection under load.
         if (s.has("margin")) setMarginLimits(*k, s["margin"], c.model);
         if (s.has("bound")) {
           const Reader b = s["bound"];
           const int i = attempt(b, [&] { return findNameOrThrow(b.string(), {"model", "command"}, "JointLimits bound"); });
           k->setBoundCommand(i == 1);
         }
         return k;
       }},
      {"AccelerationLimits", "mot/constraints/velocity/acceleration_limits.h",
       "|v − v_prev| ≤ a_max dt",
       {{"dt", "s (default run.dt)"},
        {"a_max", "NUMBER or {joint: value, default: value} (default 5·v_max: the velocity limit in 0.2 s)"},
        {"within", "[constraint names defined above]: this constraint's box yields to their bounds"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         // Default: every joint may reach its velocity limit in 0.2 s (COMAN: 4 rad/s → 20 rad/s²); the
         // floating base's v_max is +∞, so it stays free.
         const Eigen::VectorXd a = s.has("a_max") ? perJoint(s["a_max"], c.model) : Eigen::VectorXd(5.0 * c.model->vMax());
         return box<vc::AccelerationLimits>(name, s, c, "a_max", a);
       }},
      {"JerkLimits", "mot/constraints/velocity/jerk_limits.h",
       "the change of acceleration per period",
       {{"dt", "s (default run.dt)"},
        {"j_max", "required: NUMBER or {joint: value, default: value} (rad/s³)"},
        {"within", "[constraint names defined above]: this constraint's box yields to their bounds"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         return box<vc::JerkLimits>(name, s, c, "j_max", perJoint(s.required("j_max"), c.model));
       }},
      {"VelocityLimits", "mot/constraints/velocity/velocity_limits.h",
       "|v| within the URDF's velocity limits",
       {{"scale", "(1) times the limits"}, {"limits", "[nv] (default the URDF's)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         auto k = attempt(s, [&] { return std::make_shared<vc::VelocityLimits>(c.model, s.number("scale", 1.0), name); });
         if (s.has("limits")) {
           const Reader r = s["limits"];
           const Eigen::VectorXd v = r.vector(c.model->nv());
           attempt(r, [&] {
             k->setLimits(v);
             return 0;
           });
         }
         return k;
       }},
      {"TorqueLimits", "mot/constraints/velocity/torque_limits.h",
       "the quasi-static joint torques within their limits",
       {{"dt", "s (default run.dt)"},
        {"scale", "(1) times the limits"},
        {"limits", "NUMBER or {joint or SRDF group: N m, default: N m}; others: the URDF's effort, which a joint must then have"},
        {"links", "[...] links whose wrenches enter (in mot sim the simulator's contact wrenches of sim.contacts)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double dt = dtOf(s, c), scale = s.number("scale", 1.0);
         std::vector<std::string> links;
         if (s.has("links")) {
           const Reader list = s["links"];
           links = list.strings();
           for (std::size_t i = 0; i < links.size(); ++i) list[i].link(c.model);
         }
         // With `limits` the URDF's may be missing: every joint then needs one, from the file or the URDF.
         const bool given = s.has("limits");
         auto k = attempt(s.has("scale") ? s["scale"] : s, [&] {
           return std::make_shared<vc::TorqueLimits>(c.model, dt, scale, links, name, !given);
         });
         if (given) {
           const Reader r = s["limits"];
           const Eigen::VectorXd limits = torqueLimits(r, c);
           attempt(r, [&] {
             k->setLimits(limits);
             return 0;
           });
         }
         return k;
       }},
      {"CartesianPosition", "mot/constraints/velocity/cartesian_position.h",
       "a link (or the CoM) within half-spaces n·p ≤ d",
       {{"link", "the link (or com: true)"},
        {"com", "bool: the CoM instead of a link"},
        {"normals", "[[3] x k]"},
        {"offsets", "[k] m"},
        {"dt", "s (default run.dt)"},
        {"base_link", "the frame (default world)"},
        {"gain", "(0, 1] (1)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Eigen::MatrixXd N = s.required("normals").matrix(-1, 3);
         const Eigen::VectorXd d = s.required("offsets").vector(static_cast<int>(N.rows()));
         const double dt = dtOf(s, c), gain = s.number("gain", 1.0);
         if (s.boolean("com", false)) {
           if (s.has("link")) s["link"].fail("give either 'link' or 'com: true', not both");
           return attempt(s, [&] {
             return std::make_shared<vc::CartesianPosition>(c.model, vc::CartesianPosition::CoM{}, N, d, dt, gain, name);
           });
         }
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         return attempt(s, [&] {
           return std::make_shared<vc::CartesianPosition>(c.model, link, N, d, dt, base, gain, name);
         });
       }},
      {"CartesianVelocity", "mot/constraints/velocity/cartesian_velocity.h",
       "a link's twist within limits",
       {{"link", "required: the link"},
        {"limits", "[6] m/s, rad/s"},
        {"base_link", "the frame (default world)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         const model::Vector6d limits = s.required("limits").vector(6);
         return attempt(s, [&] { return std::make_shared<vc::CartesianVelocity>(c.model, link, limits, base, name); });
       }},
      {"CoMVelocity", "mot/constraints/velocity/com_velocity.h",
       "the CoM's velocity within limits",
       {{"limits", "[3] m/s"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Eigen::Vector3d limits = vector3(s.required("limits"));
         return attempt(s, [&] { return std::make_shared<vc::CoMVelocity>(c.model, limits, name); });
       }},
      {"ConvexHull", "mot/constraints/velocity/convex_hull.h",
       "the CoM inside the support polygon (also named StaticStability, the paper's name)",
       {{"links", "required: the contact links"},
        {"points", "[[3] per link] (default the link origins)"},
        {"dt", "s (default run.dt)"},
        {"margin", "m inside the hull (0)"},
        {"gain", "(0, 1] (1)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Reader links_node = s.required("links");
         const std::vector<std::string> links = links_node.strings();
         for (std::size_t i = 0; i < links.size(); ++i) links_node[i].link(c.model);
         const double dt = dtOf(s, c), margin = s.number("margin", 0.0), gain = s.number("gain", 1.0);
         if (s.has("points")) {
           const Eigen::MatrixXd P = s["points"].matrix(static_cast<int>(links.size()), 3);
           std::vector<Eigen::Vector3d> points;
           for (Eigen::Index i = 0; i < P.rows(); ++i) points.emplace_back(P.row(i).transpose());
           return attempt(s, [&] {
             return std::make_shared<vc::ConvexHull>(c.model, links, points, dt, margin, gain, name);
           });
         }
         return attempt(s, [&] { return std::make_shared<vc::ConvexHull>(c.model, links, dt, margin, gain, name); });
       }},
      {"SelfCollision", "mot/constraints/velocity/self_collision.h",
       "velocity dampers between the robot's own capsules",
       {{"d_s", "m (0.02): the closest allowed distance"},
        {"d_i", "m (0.10): where the damper starts"},
        {"xi", "m/s (0.2): its gain"},
        {"max_rows", "(32) the closest pairs kept"},
        {"pairs", "[[link, link], ...] (default every non-adjacent pair minus the SRDF's disable_collisions)"},
        {"keep", "all | [[link, link], ...]: pairs kept even when closer than d_s at the start (default: dropped, and reported)"},
        {"radius", "{link: m}: the fitted capsules' radii"},
        {"within", "[bound constraints defined above]: the rows yield to them"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const auto geometry = collisionGeometry(s, c);
         auto pairList = [&](const Reader& list) {
           std::vector<std::pair<int, int>> pairs;
           for (std::size_t i = 0; i < list.size(); ++i) {
             const std::vector<std::string> two = list[i].strings();
             if (two.size() != 2) list[i].fail("a pair is two link names, [link_a, link_b]");
             pairs.push_back(attempt(list[i], [&] { return geometry->pairsOf({{two[0], two[1]}}).front(); }));
           }
           return pairs;
         };
         std::vector<std::pair<int, int>> pairs, keep;
         if (s.has("pairs")) pairs = pairList(s["pairs"]);
         bool keep_all = false;
         if (s.has("keep")) {
           const Reader k = s["keep"];
           if (k.isScalar()) {
             if (k.string() != "all") k.fail("keep is 'all' or a list of pairs [[link_a, link_b], ...]");
             keep_all = true;
           } else {
             keep = pairList(k);
           }
         }
         auto k = attempt(s, [&] {
           return std::make_shared<vc::SelfCollision>(c.model, *geometry, damperOptions(s), pairs, keep, keep_all, name);
         });
         yieldTo(*k, s, c);
         return k;
       }},
      {"CollisionAvoidance", "mot/constraints/velocity/collision_avoidance.h",
       "velocity dampers between the robot and the world section's boxes and planes (not the ground)",
       {{"d_s", "m (0.02)"},
        {"d_i", "m (0.10)"},
        {"xi", "m/s (0.2)"},
        {"max_rows", "(32)"},
        {"links", "[...] (default every link with shapes)"},
        {"radius", "{link: m}"},
        {"within", "[bound constraints defined above]: the rows yield to them"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const auto geometry = collisionGeometry(s, c);
         std::vector<std::string> links;
         if (s.has("links")) {
           const Reader list = s["links"];
           links = list.strings();
           for (std::size_t i = 0; i < links.size(); ++i) attempt(list[i], [&] { return geometry->link(links[i]).link_id; });
         }
         // The world's boxes and planes (the ground is where the feet stand: not an obstacle).
         std::vector<collision::Shape> obstacles;
         for (const auto& b : c.world.boxes) {
           obstacles.push_back(collision::Shape::box(b.size, b.pose));
           obstacles.back().name = b.name;
         }
         for (const auto& pl : c.world.planes) {
           obstacles.push_back(collision::Shape::plane(pl.pose));
           obstacles.back().name = pl.name;
         }
         if (obstacles.empty()) s.fail("CollisionAvoidance needs obstacles: the world section has no boxes or planes");
         auto k = attempt(s, [&] {
           return std::make_shared<vc::CollisionAvoidance>(c.model, *geometry, obstacles, damperOptions(s), links, name);
         });
         yieldTo(*k, s, c);
         return k;
       }},
  };
  return types;
}

// ---- force constraints ----
const std::vector<ConstraintType>& forceConstraints() {
  static const std::vector<ConstraintType> types = {
      {"FrictionCones", "mot/constraints/force/friction_cones.h",
       "each contact force inside its linearised friction cone",
       {{"mu", "number, or one per contact"},
        {"linearization", "inscribed | per_axis (inscribed)"},
        {"min_normal_force", "N (0)"},
        {"normal", "[3] world axes: every cone about this direction, the ground's normal (default: each contact link's z axis)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const auto withNormal = [&](std::shared_ptr<fc::FrictionCones> k) {
           if (s.has("normal")) {
             const Eigen::Vector3d n = vector3(s["normal"]);
             attempt(s["normal"], [&] {
               k->setWorldNormal(n);
               return 0;
             });
           }
           return k;
         };
         auto linearization = fc::ConeLinearization::Inscribed;
         if (s.has("linearization")) {
           const Reader r = s["linearization"];
           const std::vector<std::string> names = {"inscribed", "per_axis"};
           const int i = attempt(r, [&] { return findNameOrThrow(r.string(), names, "cone linearization"); });
           linearization = i == 0 ? fc::ConeLinearization::Inscribed : fc::ConeLinearization::PerAxis;
         }
         const double f_min = s.number("min_normal_force", 0.0);
         const Reader mu = s.required("mu");
         if (mu.isSequence()) {
           const Eigen::VectorXd m = mu.vector(c.contacts->size());
           return withNormal(attempt(s, [&] { return std::make_shared<fc::FrictionCones>(c.contacts, m, linearization, f_min, name); }));
         }
         const double m = mu.number();
         return withNormal(attempt(s, [&] { return std::make_shared<fc::FrictionCones>(c.contacts, m, linearization, f_min, name); }));
       }},
      {"WrenchLimits", "mot/constraints/force/wrench_limits.h",
       "each wrench within bounds",
       {{"limit", "a number: |w_i| ≤ limit"}, {"lower", "[6 | 3]"}, {"upper", "[6 | 3]"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         if (s.has("limit")) {
           if (s.has("lower") || s.has("upper")) s["limit"].fail("give either 'limit' or 'lower' and 'upper'");
           const double limit = s["limit"].number();
           return attempt(s, [&] { return std::make_shared<fc::WrenchLimits>(c.contacts, limit, name); });
         }
         const Eigen::VectorXd lower = s.required("lower").vector(c.contacts->wrenchSize());
         const Eigen::VectorXd upper = s.required("upper").vector(c.contacts->wrenchSize());
         return attempt(s, [&] { return std::make_shared<fc::WrenchLimits>(c.contacts, lower, upper, name); });
       }},
      {"CoP", "mot/constraints/force/cop.h",
       "each surface contact's centre of pressure inside its sole",
       {{"rectangle", "[x_min, x_max, y_min, y_max] m, in the sole's frame"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Eigen::VectorXd r = s.required("rectangle").vector(4);
         const fc::Rectangle rectangle{r[0], r[1], r[2], r[3]};
         return attempt(s, [&] { return std::make_shared<fc::CoP>(c.contacts, rectangle, name); });
       }},
      {"NormalTorque", "mot/constraints/force/normal_torque.h",
       "the torque about each sole's normal within what friction holds",
       {{"half_length_x", "m"}, {"half_length_y", "m"}, {"mu", "the friction coefficient"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double X = s.required("half_length_x").number(), Y = s.required("half_length_y").number(),
                      mu = s.required("mu").number();
         return attempt(s, [&] { return std::make_shared<fc::NormalTorque>(c.contacts, X, Y, mu, name); });
       }},
  };
  return types;
}

// ---- acceleration tasks (inverse dynamics: x = [qddot ; wrenches], mot/stack/layout.h) ----

// `kp` (1/s²) and `kd` (1/s; default 2 √kp) of an acceleration task.
void accelerationGains(at::AccelerationTask& t, const Reader& s) {
  if (!s.has("kp") && !s.has("kd")) return;
  const Reader where = s.has("kp") ? s["kp"] : s["kd"];
  const double kp = s.number("kp", t.kp());
  attempt(where, [&] {
    if (s.has("kd"))
      t.setGains(kp, s["kd"].number());
    else
      t.setGains(kp);
    return 0;
  });
}

// Every acceleration task's PD gains.
std::vector<KeyDoc> withGains(std::vector<KeyDoc> keys) {
  keys.push_back({"kp", "1/s² (0)"});
  keys.push_back({"kd", "1/s (2 √kp)"});
  return keys;
}

// The type named `name` in a table (for the families that share types).
template <class T>
T typeNamed(const std::vector<T>& types, const std::string& name) {
  for (const auto& t : types)
    if (t.name == name) return t;
  throw std::logic_error("task_factory: no type " + name);
}

const std::vector<TaskType>& accelerationTasks() {
  static const std::vector<TaskType> types = {
      {"Cartesian", "mot/tasks/acceleration/cartesian.h",
       "J q̈ = ẍ_ref + K_d (ẋ_ref − J v) + K_p e − J̇ v, relative to base_link",
       withGains({{"link", "required: the controlled link"},
        {"base_link", "the frame the pose is taken in (default world)"},
        {"offset", "[3] m: a point on the link instead of its origin (link frame)"},
        {"body_frame", "bool (false): the rows in the link's axes"},
        {"reference", "{position: [3], orientation: [w, x, y, z]} in the base frame (default the current pose)"}}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         auto t = attempt(s, [&] { return std::make_shared<at::Cartesian>(c.model, link, base, name); });
         cartesianKeys(*t, s);
         accelerationGains(*t, s);
         return t;
       }},
      {"CoM", "mot/tasks/acceleration/com.h",
       "the CoM's acceleration, PD towards its reference",
       withGains({{"reference", "[3] m, world (default the current CoM)"}}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<at::CoM>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         accelerationGains(*t, s);
         return t;
       }},
      {"Postural", "mot/tasks/acceleration/postural.h",
       "q̈ = K_p (q_ref − q) − K_d v",
       withGains({{"reference", "{joint: value} (others: the initial configuration)"},
        {"coordinates", "joints | all (default joints: the base is the contacts' business)"}}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         // The acceleration posture's default is the joints alone (the base is the contacts' business).
         auto coordinates = at::Postural::Coordinates::Joints;
         if (s.has("coordinates") && posturalCoordinates(s) == vt::Postural::Coordinates::All)
           coordinates = at::Postural::Coordinates::All;
         auto t = std::make_shared<at::Postural>(c.model, name, coordinates);
         if (s.has("reference")) t->setReference(postureReference(s["reference"], c));
         accelerationGains(*t, s);
         return t;
       }},
      {"Contact", "mot/tasks/acceleration/contact.h",
       "J q̈ + J̇ v = 0 for a link in contact",
       withGains({{"link", "required: the contact link"}}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         auto t = attempt(s, [&] { return std::make_shared<at::Contact>(c.model, link, c.contacts->type(), name); });
         accelerationGains(*t, s);
         return t;
       }},
      {"Gaze", "mot/tasks/acceleration/gaze.h",
       "a link's axis pointed at a target: s̈ = K_p e − K_d ṡ (3 rows, rank 2)",
       withGains({{"link", "required: the link (a camera)"},
        {"axis", "[3] the link-frame axis (default x)"},
        {"target", "[3] m, world (default 1 m along the axis)"}}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const Eigen::Vector3d axis = s.has("axis") ? vector3(s["axis"]) : Eigen::Vector3d::UnitX();
         auto t = attempt(s, [&] { return std::make_shared<at::Gaze>(c.model, link, axis, name); });
         if (s.has("target")) t->setTarget(vector3(s["target"]));
         accelerationGains(*t, s);
         return t;
       }},
      {"AngularMomentum", "mot/tasks/acceleration/angular_momentum.h",
       "the rate of the centroidal angular momentum",
       withGains({{"reference", "[3] N m s (0)"}}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<at::AngularMomentum>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         accelerationGains(*t, s);
         return t;
       }},
      {"DynamicFeasibility", "mot/tasks/acceleration/dynamic_feasibility.h",
       "the floating-base rows of M q̈ + h = Σ Jᵢᵀ wᵢ, as a task",
       {},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         return attempt(s, [&] { return std::make_shared<at::DynamicFeasibility>(c.model, c.contacts, name); });
       }},
      // The wrench tasks of the force family, on the wrench blocks.
      typeNamed(forceTasks(), "Wrench"),
      typeNamed(forceTasks(), "Wrenches"),
      typeNamed(forceTasks(), "Regularization"),
  };
  return types;
}

const std::vector<ConstraintType>& accelerationConstraints() {
  static const std::vector<ConstraintType> types = {
      {"DynamicFeasibility", "mot/tasks/acceleration/dynamic_feasibility.h",
       "the floating-base rows of M q̈ + h = Σ Jᵢᵀ wᵢ as equalities (an inverse-dynamics stack needs it)",
       {},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         // The floating-base rows of the equations of motion as equalities (the usual place of the dynamics).
         auto dynamics = attempt(s, [&] { return std::make_shared<at::DynamicFeasibility>(c.model, c.contacts, name); });
         return std::make_shared<constraints::TaskToConstraint>(dynamics);
       }},
      {"TorqueLimits", "mot/constraints/acceleration/torque_limits.h",
       "τ = M q̈ + h − Σ Jᵢᵀ wᵢ within the effort limits",
       {{"scale", "(1) times the limits"},
        {"limits", "NUMBER or {joint or SRDF group: N m, default: N m}; others: the URDF's effort"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double scale = s.number("scale", 1.0);
         if (!s.has("limits"))
           return attempt(s.has("scale") ? s["scale"] : s,
                          [&] { return std::make_shared<ac::TorqueLimits>(c.model, c.contacts, scale, name); });
         const Reader r = s["limits"];
         Eigen::VectorXd limits = torqueLimits(r, c);
         if (c.model->isFloatingBase()) limits.head<6>().setZero();
         limits *= scale;  // the file's limits and the URDF's alike
         return attempt(r, [&] { return std::make_shared<ac::TorqueLimits>(c.model, c.contacts, limits, name); });
       }},
      {"JointLimits", "mot/constraints/acceleration/joint_limits.h",
       "joint position limits as viable bounds on q̈",
       {{"dt", "s (default run.dt)"},
        {"a_max", "required: NUMBER or {joint: value, default: value} (rad/s²)"},
        {"margin", "rad or m inside the URDF limits (0; at most a quarter of a range)"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double dt = dtOf(s, c);
         const Reader a = s.required("a_max");
         ac::JointLimits::Ptr k;
         if (a.isScalar()) {
           const double a_max = a.number();
           k = attempt(a, [&] { return std::make_shared<ac::JointLimits>(c.model, dt, a_max, name); });
         } else {
           const Eigen::VectorXd a_max = perJoint(a, c.model);
           k = attempt(a, [&] { return std::make_shared<ac::JointLimits>(c.model, dt, a_max, name); });
         }
         // Inside the URDF's limits: a simulator's soft limit (MuJoCo's) is then not touched.
         if (s.has("margin")) setMarginLimits(*k, s["margin"], c.model);
         return k;
       }},
      {"VelocityLimits", "mot/constraints/acceleration/velocity_limits.h",
       "|v + q̈ dt| within the URDF's velocity limits",
       {{"dt", "s (default run.dt)"}, {"scale", "(1) times the limits"}},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double dt = dtOf(s, c);
         return attempt(s, [&] { return std::make_shared<ac::VelocityLimits>(c.model, dt, s.number("scale", 1.0), name); });
       }},
      // The force family's constraints, on the wrench blocks.
      typeNamed(forceConstraints(), "FrictionCones"),
      typeNamed(forceConstraints(), "WrenchLimits"),
      typeNamed(forceConstraints(), "CoP"),
      typeNamed(forceConstraints(), "NormalTorque"),
  };
  return types;
}

template <class T>
const T& findType(const std::vector<T>& types, const Reader& spec, const std::string& family) {
  const Reader type = spec.required("type");
  // Other names of a type: the founding paper's StaticStability is MoT's ConvexHull.
  static const std::vector<std::pair<std::string, std::string>> aliases = {{"StaticStability", "ConvexHull"}};
  std::string name = type.string();
  for (const auto& [alias, primary] : aliases)
    if (name == alias) name = primary;
  std::vector<std::string> names;
  for (const auto& t : types) names.push_back(t.name);
  const int i = attempt(type, [&] { return findNameOrThrow(name, names, family + " type"); });
  return types[static_cast<std::size_t>(i)];
}

// The key names a type accepts: the common ones and its own.
std::vector<std::string> keyNames(const std::vector<KeyDoc>& common, const std::vector<KeyDoc>& own) {
  std::vector<std::string> out;
  for (const auto* keys : {&common, &own})
    for (const auto& k : *keys) out.push_back(k.name);
  return out;
}

}  // namespace

// The velocity coordinates of an SRDF group's joints: its named joints, the joints along its chains (those
// that move the tip relative to the base) and its subgroups'. Empty for an unknown group.
std::vector<int> groupJoints(const model::ModelInterface& model, const std::string& name, int depth) {
  std::vector<int> out;
  const auto* group = model.srdf().findGroup(name);
  if (!group || depth > 16) return out;
  for (const auto& j : group->joints)
    if (std::find(model.jointNames().begin(), model.jointNames().end(), j) != model.jointNames().end())
      out.push_back(model.jointIndexV(j));
  Eigen::MatrixXd J(6, model.nv());
  for (const auto& chain : group->chains) {
    model.getRelativeJacobian(model.linkId(chain.tip_link), model.linkId(chain.base_link), J);
    for (int i = model.isFloatingBase() ? 6 : 0; i < model.nv(); ++i)
      if (J.col(i).norm() > 1e-9) out.push_back(i);
  }
  for (const auto& sub : group->subgroups)
    for (int i : groupJoints(model, sub, depth + 1)) out.push_back(i);
  return out;
}

// A per-joint value: one number for every joint, or {joint or SRDF group: value, ..., default: value}
// (a joint named after a group's entry wins over the group). Size nv.
Eigen::VectorXd jointValues(const Reader& r, const model::ModelInterface& model, double fallback) {
  Eigen::VectorXd out = Eigen::VectorXd::Constant(model.nv(), fallback);
  const int first = model.isFloatingBase() ? 6 : 0;
  auto value = [](const Reader& x) {
    const double v = x.number();
    if (!(v >= 0) || !std::isfinite(v)) x.fail("must be finite and >= 0");
    return v;
  };
  if (!r.isMap()) {
    out.setConstant(value(r));
    return out;
  }
  if (r.has("default")) out.setConstant(value(r["default"]));
  const auto& joints = model.jointNames();
  for (const auto& [name, x] : r.entries()) {  // groups first: a joint's own entry then overrides its group's
    if (name == "default" || std::find(joints.begin(), joints.end(), name) != joints.end()) continue;
    const std::vector<int> members = groupJoints(model, name);
    if (members.empty()) attempt(x, [&, &name = name] { return model.jointIndexV(name); });  // unknown: suggestions
    for (int iv : members) out[iv] = value(x);
  }
  for (const auto& [joint, x] : r.entries()) {
    if (joint == "default" || std::find(joints.begin(), joints.end(), joint) == joints.end()) continue;
    const int iv = model.jointIndexV(joint);
    if (iv < first) x.fail("the floating base takes no per-joint value");
    out[iv] = value(x);
  }
  return out;
}

const std::vector<KeyDoc>& commonTaskKeys() {
  static const std::vector<KeyDoc> keys = {
      {"type", "required: the task's type"},
      {"lambda", "the gain (1/s) of a velocity task's error (velocity tasks only)"},
      {"weight", "a number, a list of r numbers (a diagonal) or r lists of r numbers; r = the rows after `indices`"},
      {"active", "bool (true)"},
      {"indices", "[rows]: the `%` operator; the name then stands for the SubTask, and weight applies to it"},
      {"disabled_joints", "[joints] whose columns the task may not use (a velocity task's v, an acceleration task's qddot)"},
  };
  return keys;
}
const std::vector<KeyDoc>& commonConstraintKeys() {
  static const std::vector<KeyDoc> keys = {
      {"type", "required: the constraint's type"},
      {"active", "bool (true)"},
      {"indices", "[rows]: the `%` operator, rows numbered as in SubConstraint"},
  };
  return keys;
}

tasks::Task::Ptr buildTask(const std::string& name, const Reader& spec, const BuildContext& context) {
  spec.requireMap("a task (type: ..., ...)");
  const bool force = context.contacts != nullptr;
  const auto& type = context.acceleration ? findType(accelerationTasks(), spec, "acceleration task")
                                          : findType(force ? forceTasks() : velocityTasks(), spec, force ? "force task" : "velocity task");
  spec.checkKeys(keyNames(commonTaskKeys(), type.keys), "a " + type.name + " task");
  return type.build(name, spec, context);
}

constraints::Constraint::Ptr buildConstraint(const std::string& name, const Reader& spec,
                                             const BuildContext& context) {
  spec.requireMap("a constraint (type: ..., ...)");
  const bool force = context.contacts != nullptr;
  const auto& type = context.acceleration ? findType(accelerationConstraints(), spec, "acceleration constraint")
                                          : findType(force ? forceConstraints() : velocityConstraints(), spec,
                                                     force ? "force constraint" : "velocity constraint");
  spec.checkKeys(keyNames(commonConstraintKeys(), type.keys), "a " + type.name + " constraint");
  return type.build(name, spec, context);
}

}  // namespace mot::io::detail

namespace mot::io {

std::vector<TypeDoc> problemTypes() {
  using namespace detail;
  std::vector<TypeDoc> out;
  auto add = [&](const auto& table, const char* family, const char* kind) {
    for (const auto& t : table) out.push_back({family, kind, t.name, t.header, t.summary, t.keys});
  };
  add(velocityTasks(), "velocity", "task");
  add(velocityConstraints(), "velocity", "constraint");
  add(forceTasks(), "force", "task");
  add(forceConstraints(), "force", "constraint");
  add(accelerationTasks(), "acceleration", "task");
  add(accelerationConstraints(), "acceleration", "constraint");
  return out;
}

const std::vector<KeyDoc>& commonKeys(std::string_view kind) {
  if (kind == "task") return detail::commonTaskKeys();
  if (kind == "constraint") return detail::commonConstraintKeys();
  throw std::invalid_argument("commonKeys: kind is 'task' or 'constraint', not '" + std::string(kind) + "'");
}

}  // namespace mot::io

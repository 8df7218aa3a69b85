#include "task_factory.h"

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

template <class Result>
struct Type {
  std::string name;
  std::vector<std::string> keys;  // the type's own keys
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
    const double x = r.number();
    if (!(x > 0)) r.fail("must be > 0");
    out.tail(model.nv() - first).setConstant(x);
    return out;
  }
  if (r.has("default")) {
    const double x = r["default"].number();
    if (!(x > 0)) r["default"].fail("must be > 0");
    out.tail(model.nv() - first).setConstant(x);
  }
  // A structured binding enters a lambda through an init-capture ([&, &joint = joint]): clang before 16 cannot
  // capture one directly, and the fuzz preset builds with clang 14.
  for (const auto& [joint, value] : r.entries()) {
    if (joint == "default") continue;
    const int iv = attempt(value, [&, &joint = joint] { return model.jointIndexV(joint); });
    if (iv < first) value.fail("the floating base has no joint limits");
    const double x = value.number();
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

void cartesianKeys(vt::Cartesian& t, const Reader& s) {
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
    const int iq = attempt(value, [&, &joint = joint] { return c.model.jointIndexQ(joint); });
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
  for (int i = 0; i < c.model.nv(); ++i)
    if (limits[i] < 0) {
      const double e = c.model.effortMax()[i];
      limits[i] = std::isfinite(e) && e > 0 ? e : -1.0;
    }
  for (int i = c.model.isFloatingBase() ? 6 : 0; i < c.model.nv(); ++i)
    if (!(limits[i] > 0))
      r.fail("joint '" + c.model.jointNameOfV(i) + "' needs a torque limit > 0 (the URDF gives none)");
  return limits;
}

// ---- velocity tasks ----
const std::vector<TaskType>& velocityTasks() {
  static const std::vector<TaskType> types = {
      {"Cartesian",
       {"link", "base_link", "offset", "body_frame", "reference"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         auto t = attempt(s, [&] { return std::make_shared<vt::Cartesian>(name, c.model, link, base); });
         cartesianKeys(*t, s);
         return t;
       }},
      {"CartesianAdmittance",
       {"link", "base_link", "offset", "body_frame", "reference", "sensor", "compliance", "stiffness", "cutoff",
        "wrench_reference", "dt"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         const Reader sensor = s.required("sensor");
         const std::string sensor_link = sensor.link(c.model);
         const double dt = dtOf(s, c);
         auto t = attempt(sensor, [&] {
           return std::make_shared<vt::CartesianAdmittance>(name, c.model, link, sensor_link, dt, base);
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
      {"CoM",
       {"reference"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::Com>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         return t;
       }},
      {"Postural",
       {"reference", "coordinates"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::Postural>(c.model, name, posturalCoordinates(s));
         posturalReference(*t, s, c);
         return t;
       }},
      {"JointAdmittance",
       {"reference", "coordinates", "compliance", "stiffness", "cutoff", "torque_reference", "measurement", "dt"},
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
         const int first = c.model.isFloatingBase() ? 6 : 0;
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
           const Eigen::VectorXd tau_ref = s["torque_reference"].vector(c.model.nv());
           attempt(s["torque_reference"], [&] {
             t->setTorqueReference(tau_ref);
             return 0;
           });
         }
         return t;
       }},
      {"Gaze",
       {"link", "axis", "target"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const Eigen::Vector3d axis = s.has("axis") ? vector3(s["axis"]) : Eigen::Vector3d::UnitX();
         auto t = attempt(s, [&] { return std::make_shared<vt::Gaze>(name, c.model, link, axis); });
         if (s.has("target")) t->setTarget(vector3(s["target"]));
         return t;
       }},
      {"AngularMomentum",
       {"reference"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::AngularMomentum>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         return t;
       }},
      {"LinearMomentum",
       {"reference"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::LinearMomentum>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         return t;
       }},
      {"Manipulability",
       {"link", "base_link", "step"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         auto t = attempt(s, [&] { return std::make_shared<vt::Manipulability>(name, c.model, link, base); });
         if (s.has("step")) t->setStep(s["step"].number());
         return t;
       }},
      {"MinimumEffort",
       {"step"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<vt::MinimumEffort>(c.model, name);
         if (s.has("step")) t->setStep(s["step"].number());
         return t;
       }},
      {"MinimumVelocity",
       {},
       [](const std::string& name, const Reader&, const BuildContext& c) -> tasks::Task::Ptr {
         return std::make_shared<vt::MinimumVelocity>(c.model, name);
       }},
      {"MinimumAcceleration",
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
      {"CoM",
       {"acceleration_reference", "reference", "velocity_reference", "kp", "kd", "angular_momentum_rate"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<ft::Com>(*c.contacts, name);
         if (s.has("acceleration_reference")) t->setAccelerationReference(vector3(s["acceleration_reference"]));
         if (s.has("reference") || s.has("velocity_reference")) {
           Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
           if (s.has("reference")) p = vector3(s["reference"]);
           else c.model.getCOM(p);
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
      {"Wrench",
       {"link", "reference"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const Reader link = s.required("link");
         auto t = attempt(link, [&] { return std::make_shared<ft::Wrench>(*c.contacts, link.string(), name); });
         if (s.has("reference")) t->setReference(s["reference"].vector(c.contacts->wrenchSize()));
         return t;
       }},
      {"Wrenches",
       {"reference"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<ft::Wrenches>(*c.contacts, name);
         if (s.has("reference")) t->setReference(s["reference"].vector(c.contacts->n()));
         return t;
       }},
      {"Regularization",
       {},
       [](const std::string& name, const Reader&, const BuildContext& c) -> tasks::Task::Ptr {
         return std::make_shared<ft::Regularization>(*c.contacts, 1e-3, name);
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
  if (s.has("max_rows")) {
    const double r = s["max_rows"].number();
    if (!(r >= 1) || r != std::floor(r) || r > 1e4) s["max_rows"].fail("max_rows must be a whole number >= 1");
    o.max_rows = static_cast<int>(r);
  }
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
      {"JointLimits",
       {"dt", "gain", "a_max", "margin", "bound"},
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
      {"AccelerationLimits",
       {"dt", "a_max", "within"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         // Default: every joint may reach its velocity limit in 0.2 s (COMAN: 4 rad/s → 20 rad/s²); the
         // floating base's v_max is +∞, so it stays free.
         const Eigen::VectorXd a = s.has("a_max") ? perJoint(s["a_max"], c.model) : Eigen::VectorXd(5.0 * c.model.vMax());
         return box<vc::AccelerationLimits>(name, s, c, "a_max", a);
       }},
      {"JerkLimits",
       {"dt", "j_max", "within"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         return box<vc::JerkLimits>(name, s, c, "j_max", perJoint(s.required("j_max"), c.model));
       }},
      {"VelocityLimits",
       {"scale", "limits"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         auto k = attempt(s, [&] { return std::make_shared<vc::VelocityLimits>(c.model, s.number("scale", 1.0), name); });
         if (s.has("limits")) {
           const Reader r = s["limits"];
           const Eigen::VectorXd v = r.vector(c.model.nv());
           attempt(r, [&] {
             k->setLimits(v);
             return 0;
           });
         }
         return k;
       }},
      {"TorqueLimits",
       {"dt", "scale", "limits", "links"},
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
      {"CartesianPosition",
       {"link", "com", "normals", "offsets", "dt", "base_link", "gain"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Eigen::MatrixXd N = s.required("normals").matrix(-1, 3);
         const Eigen::VectorXd d = s.required("offsets").vector(static_cast<int>(N.rows()));
         const double dt = dtOf(s, c), gain = s.number("gain", 1.0);
         if (s.boolean("com", false)) {
           if (s.has("link")) s["link"].fail("give either 'link' or 'com: true', not both");
           return attempt(s, [&] {
             return std::make_shared<vc::CartesianPosition>(name, c.model, vc::CartesianPosition::CoM{}, N, d, dt, gain);
           });
         }
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         return attempt(s, [&] {
           return std::make_shared<vc::CartesianPosition>(name, c.model, link, N, d, dt, base, gain);
         });
       }},
      {"CartesianVelocity",
       {"link", "limits", "base_link"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         const model::Vector6d limits = s.required("limits").vector(6);
         return attempt(s, [&] { return std::make_shared<vc::CartesianVelocity>(name, c.model, link, limits, base); });
       }},
      {"CoMVelocity",
       {"limits"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Eigen::Vector3d limits = vector3(s.required("limits"));
         return attempt(s, [&] { return std::make_shared<vc::CoMVelocity>(c.model, limits, name); });
       }},
      {"ConvexHull",
       {"links", "points", "dt", "margin", "gain"},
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
      {"SelfCollision",
       {"d_s", "d_i", "xi", "max_rows", "pairs", "radius", "within"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const auto geometry = collisionGeometry(s, c);
         std::vector<std::pair<int, int>> pairs;
         if (s.has("pairs")) {
           const Reader list = s["pairs"];
           std::vector<std::pair<std::string, std::string>> names;
           for (std::size_t i = 0; i < list.size(); ++i) {
             const std::vector<std::string> two = list[i].strings();
             if (two.size() != 2) list[i].fail("a pair is two link names, [link_a, link_b]");
             names.emplace_back(two[0], two[1]);
             pairs.push_back(attempt(list[i], [&] { return geometry->pairsOf({names.back()}).front(); }));
           }
         }
         auto k = attempt(s, [&] { return std::make_shared<vc::SelfCollision>(name, c.model, *geometry, damperOptions(s), pairs); });
         yieldTo(*k, s, c);
         return k;
       }},
      {"CollisionAvoidance",
       {"d_s", "d_i", "xi", "max_rows", "links", "radius", "within"},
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
           return std::make_shared<vc::CollisionAvoidance>(name, c.model, *geometry, obstacles, damperOptions(s), links);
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
      {"FrictionCones",
       {"mu", "linearization", "min_normal_force"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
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
           return attempt(s, [&] { return std::make_shared<fc::FrictionCones>(*c.contacts, m, linearization, f_min, name); });
         }
         const double m = mu.number();
         return attempt(s, [&] { return std::make_shared<fc::FrictionCones>(*c.contacts, m, linearization, f_min, name); });
       }},
      {"WrenchLimits",
       {"limit", "lower", "upper"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         if (s.has("limit")) {
           if (s.has("lower") || s.has("upper")) s["limit"].fail("give either 'limit' or 'lower' and 'upper'");
           const double limit = s["limit"].number();
           return attempt(s, [&] { return std::make_shared<fc::WrenchLimits>(*c.contacts, limit, name); });
         }
         const Eigen::VectorXd lower = s.required("lower").vector(c.contacts->wrenchSize());
         const Eigen::VectorXd upper = s.required("upper").vector(c.contacts->wrenchSize());
         return attempt(s, [&] { return std::make_shared<fc::WrenchLimits>(*c.contacts, lower, upper, name); });
       }},
      {"CoP",
       {"rectangle"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const Eigen::VectorXd r = s.required("rectangle").vector(4);
         const fc::Rectangle rectangle{r[0], r[1], r[2], r[3]};
         return attempt(s, [&] { return std::make_shared<fc::CoP>(*c.contacts, rectangle, name); });
       }},
      {"NormalTorque",
       {"half_length_x", "half_length_y", "mu"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double X = s.required("half_length_x").number(), Y = s.required("half_length_y").number(),
                      mu = s.required("mu").number();
         return attempt(s, [&] { return std::make_shared<fc::NormalTorque>(*c.contacts, X, Y, mu, name); });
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

const std::vector<std::string>& gainKeys() {
  static const std::vector<std::string> keys = {"kp", "kd"};
  return keys;
}

std::vector<std::string> withGains(std::vector<std::string> keys) {
  keys.insert(keys.end(), gainKeys().begin(), gainKeys().end());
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
      {"Cartesian",
       withGains({"link", "base_link", "reference"}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         const std::string base = s.has("base_link") ? s["base_link"].link(c.model) : "world";
         auto t = attempt(s, [&] { return std::make_shared<at::Cartesian>(name, c.model, link, base); });
         if (s.has("reference")) t->setReference(cartesianReference(s["reference"], t->reference()));
         accelerationGains(*t, s);
         return t;
       }},
      {"CoM",
       withGains({"reference"}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<at::Com>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         accelerationGains(*t, s);
         return t;
       }},
      {"Postural",
       withGains({"reference", "coordinates"}),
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
      {"Contact",
       withGains({"link"}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         const std::string link = s.required("link").link(c.model);
         auto t = attempt(s, [&] { return std::make_shared<at::Contact>(c.model, link, c.contacts->type(), name); });
         accelerationGains(*t, s);
         return t;
       }},
      {"AngularMomentum",
       withGains({"reference"}),
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         auto t = std::make_shared<at::AngularMomentum>(c.model, name);
         if (s.has("reference")) t->setReference(vector3(s["reference"]));
         accelerationGains(*t, s);
         return t;
       }},
      {"DynamicFeasibility",
       {},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> tasks::Task::Ptr {
         return attempt(s, [&] { return std::make_shared<at::DynamicFeasibility>(c.model, *c.contacts, name); });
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
      {"DynamicFeasibility",
       {},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         // The floating-base rows of the equations of motion as equalities (the usual place of the dynamics).
         auto dynamics = attempt(s, [&] { return std::make_shared<at::DynamicFeasibility>(c.model, *c.contacts, name); });
         return std::make_shared<constraints::TaskToConstraint>(dynamics);
       }},
      {"TorqueLimits",
       {"scale", "limits"},
       [](const std::string& name, const Reader& s, const BuildContext& c) -> constraints::Constraint::Ptr {
         const double scale = s.number("scale", 1.0);
         if (!s.has("limits"))
           return attempt(s.has("scale") ? s["scale"] : s,
                          [&] { return std::make_shared<ac::TorqueLimits>(c.model, *c.contacts, scale, name); });
         const Reader r = s["limits"];
         Eigen::VectorXd limits = torqueLimits(r, c);
         if (c.model.isFloatingBase()) limits.head<6>().setZero();
         limits *= scale;  // the file's limits and the URDF's alike
         return attempt(r, [&] { return std::make_shared<ac::TorqueLimits>(c.model, c.contacts, limits, name); });
       }},
      {"JointLimits",
       {"dt", "a_max", "margin"},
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
      {"VelocityLimits",
       {"dt", "scale"},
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

std::vector<std::string> concat(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> out = a;
  out.insert(out.end(), b.begin(), b.end());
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

const std::vector<std::string>& commonTaskKeys() {
  static const std::vector<std::string> keys = {"type", "lambda", "weight", "active", "indices", "disabled_joints"};
  return keys;
}
const std::vector<std::string>& commonConstraintKeys() {
  static const std::vector<std::string> keys = {"type", "active", "indices"};
  return keys;
}

tasks::Task::Ptr buildTask(const std::string& name, const Reader& spec, const BuildContext& context) {
  spec.requireMap("a task (type: ..., ...)");
  const bool force = context.contacts != nullptr;
  const auto& type = context.acceleration ? findType(accelerationTasks(), spec, "acceleration task")
                                          : findType(force ? forceTasks() : velocityTasks(), spec, force ? "force task" : "velocity task");
  spec.checkKeys(concat(commonTaskKeys(), type.keys), "a " + type.name + " task");
  return type.build(name, spec, context);
}

constraints::Constraint::Ptr buildConstraint(const std::string& name, const Reader& spec,
                                             const BuildContext& context) {
  spec.requireMap("a constraint (type: ..., ...)");
  const bool force = context.contacts != nullptr;
  const auto& type = context.acceleration ? findType(accelerationConstraints(), spec, "acceleration constraint")
                                          : findType(force ? forceConstraints() : velocityConstraints(), spec,
                                                     force ? "force constraint" : "velocity constraint");
  spec.checkKeys(concat(commonConstraintKeys(), type.keys), "a " + type.name + " constraint");
  return type.build(name, spec, context);
}

}  // namespace mot::io::detail

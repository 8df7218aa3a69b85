// mot.constraints, mot.constraints.velocity, mot.constraints.force: every constraint, with the operators of
// mot/constraints/aggregated.h and sub_constraint.h:  c1 + c2,  c % [rows].
// A, lowerA, upperA, lowerBound, upperBound are read-only views of the constraint's own data.
#include <algorithm>

#include "common.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/constant.h"
#include "mot/constraints/force/cop.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/normal_torque.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/constraints/sub_constraint.h"
#include "mot/constraints/task_to_constraint.h"
#include "mot/constraints/velocity/acceleration_limits.h"
#include "mot/constraints/velocity/cartesian_position.h"
#include "mot/constraints/velocity/cartesian_velocity.h"
#include "mot/constraints/velocity/com_velocity.h"
#include "mot/constraints/velocity/convex_hull.h"
#include "mot/constraints/velocity/jerk_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/torque_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"

namespace mot::python {
namespace {

using constraints::Constraint;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using CRef = const Eigen::Ref<const VectorXd>&;
using MRef = const Eigen::Ref<const MatrixXd>&;
constexpr auto kView = py::return_value_policy::reference_internal;
constexpr auto kCopy = py::return_value_policy::copy;

// `c1 + c2` is C++'s aggregate(c1, c2) (the same constraint twice kept once). Python holds both operands,
// so none is a temporary to splice: `c1 + c2 + c3` nests; Aggregated([c1, c2, c3]) is the flat one.
py::object add(const py::object& self, const py::object& other) {
  if (!py::isinstance<Constraint>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
  return py::cast(constraints::aggregate(self.cast<Constraint::Ptr>(), other.cast<Constraint::Ptr>()));
}

void bindBase(py::module_& m) {
  py::class_<Constraint, Constraint::Ptr> c(m, "Constraint",
                                            "lower ≤ x ≤ upper and/or lA ≤ A x ≤ uA (mot/constraints/constraint.h).");
  c.def("name", &Constraint::name)
      .def("blocks", [](const Constraint& k) { return blocksToPython(k.blocks()); },
           "The blocks of x it acts on, [(name, size)]; [] means all of x.")
      .def("n", &Constraint::n)
      .def("rows", &Constraint::rows)
      .def("hasBounds", &Constraint::hasBounds)
      .def("update", &Constraint::update)
      .def("updateNode", &Constraint::updateNode)
      .def("afterSolve", &Constraint::afterSolve, py::arg("x"), "The after-solve hook (AutoStack.afterSolve calls it).")
      .def("childConstraints", &Constraint::childConstraints)
      .def("childTasks", &Constraint::childTasks)
      .def("A", &Constraint::A, kView)
      .def("lowerA", &Constraint::lowerA, kView)
      .def("upperA", &Constraint::upperA, kView)
      .def("lowerBound", &Constraint::lowerBound, kView)
      .def("upperBound", &Constraint::upperBound, kView)
      .def("setActive", &Constraint::setActive, py::arg("active"))
      .def("isActive", &Constraint::isActive)
      .def("violation", &Constraint::violation, py::arg("x"))
      .def("__repr__",
           [](const Constraint& k) {
             return "<mot constraint '" + k.name() + "' n=" + std::to_string(k.n()) +
                    " rows=" + std::to_string(k.rows()) + (k.hasBounds() ? " bounds>" : ">");
           })
      .def("__add__", &add, py::is_operator())
      .def(
          "__mod__",
          [](const Constraint::Ptr& k, std::vector<int> rows) {
            return std::make_shared<constraints::SubConstraint>(k, rows);
          },
          py::is_operator(), "constraint % [rows]: bounds first (rows 0..n-1), then the general rows.");

  py::class_<constraints::Constant, Constraint, constraints::Constant::Ptr>(m, "Constant")
      .def(py::init<std::string, CRef, CRef>(), py::arg("name"), py::arg("lower"), py::arg("upper"))
      .def(py::init<std::string, MRef, CRef, CRef>(), py::arg("name"), py::arg("A"), py::arg("lA"), py::arg("uA"))
      .def("setBounds", &constraints::Constant::setBounds, py::arg("lower"), py::arg("upper"))
      .def("setRows", &constraints::Constant::setRows, py::arg("A"), py::arg("lA"), py::arg("uA"));
  py::class_<constraints::Aggregated, Constraint, constraints::Aggregated::Ptr>(m, "Aggregated")
      .def(py::init<std::vector<Constraint::Ptr>, std::string>(), py::arg("constraints"), py::arg("name") = "");
  py::class_<constraints::SubConstraint, Constraint, constraints::SubConstraint::Ptr>(m, "SubConstraint")
      .def(py::init<Constraint::Ptr, std::vector<int>, std::string>(), py::arg("constraint"), py::arg("rows"),
           py::arg("name") = "");
  using constraints::TaskToConstraint;
  py::class_<TaskToConstraint, Constraint, TaskToConstraint::Ptr> t2c(m, "TaskToConstraint");
  py::enum_<TaskToConstraint::Type>(t2c, "Type")
      .value("Equality", TaskToConstraint::Type::Equality)
      .value("GreaterEqual", TaskToConstraint::Type::GreaterEqual)
      .value("LessEqual", TaskToConstraint::Type::LessEqual);
  t2c.def(py::init<tasks::Task::Ptr, TaskToConstraint::Type>(), py::arg("task"),
          py::arg("type") = TaskToConstraint::Type::Equality)
      .def("type", &TaskToConstraint::type);
}

void bindVelocity(py::module_& m) {
  using namespace constraints::velocity;
  py::class_<CartesianPosition, Constraint, CartesianPosition::Ptr> cp(m, "CartesianPosition");
  py::class_<CartesianPosition::CoM>(cp, "CoM", "Tag: constrain the CoM instead of a link.").def(py::init<>());
  cp.def(py::init([](const ModelPtr& model, const std::string& link, MRef N, CRef d, double dt,
                     const std::string& base, double gain, std::string name) {
           checkNotNull(model.get(), "CartesianPosition: model");
           return std::make_shared<CartesianPosition>(model, link, N, d, dt, base, gain, std::move(name));
         }),
         py::arg("model"), py::arg("link"), py::arg("N"), py::arg("d"), py::arg("dt"),
         py::arg("base_link") = "world", py::arg("gain") = 1.0, py::arg("name") = "")
      .def(py::init([](const ModelPtr& model, CartesianPosition::CoM tag, MRef N, CRef d, double dt,
                       double gain, std::string name) {
             checkNotNull(model.get(), "CartesianPosition: model");
             return std::make_shared<CartesianPosition>(model, tag, N, d, dt, gain, std::move(name));
           }),
           py::arg("model"), py::arg("com"), py::arg("N"), py::arg("d"), py::arg("dt"),
           py::arg("gain") = 1.0, py::arg("name") = "com_position")
      .def("setPlanes", &CartesianPosition::setPlanes, py::arg("N"), py::arg("d"));

  py::class_<CartesianVelocity, Constraint, CartesianVelocity::Ptr>(m, "CartesianVelocity")
      .def(py::init([](const ModelPtr& model, const std::string& link, const model::Vector6d& max,
                       const std::string& base, std::string name) {
             checkNotNull(model.get(), "CartesianVelocity: model");
             return std::make_shared<CartesianVelocity>(model, link, max, base, std::move(name));
           }),
           py::arg("model"), py::arg("link"), py::arg("twist_max"), py::arg("base_link") = "world", py::arg("name") = "")
      .def("setLimits", &CartesianVelocity::setLimits, py::arg("twist_max"));

  py::class_<CoMVelocity, Constraint, CoMVelocity::Ptr>(m, "CoMVelocity")
      .def(py::init([](const ModelPtr& model, const Vector3d& max, std::string name) {
             checkNotNull(model.get(), "CoMVelocity: model");
             return std::make_shared<CoMVelocity>(model, max, std::move(name));
           }),
           py::arg("model"), py::arg("velocity_max"), py::arg("name") = "com_velocity")
      .def("setLimits", &CoMVelocity::setLimits, py::arg("velocity_max"));

  py::class_<ConvexHull, Constraint, ConvexHull::Ptr>(m, "ConvexHull")
      .def(py::init([](const ModelPtr& model, const std::vector<std::string>& links, double dt, double margin,
                       double gain, std::string name) {
             checkNotNull(model.get(), "ConvexHull: model");
             return std::make_shared<ConvexHull>(model, links, dt, margin, gain, std::move(name));
           }),
           py::arg("model"), py::arg("links"), py::arg("dt"), py::arg("margin") = 0.0, py::arg("gain") = 1.0,
           py::arg("name") = "convex_hull")
      .def(py::init([](const ModelPtr& model, const std::vector<std::string>& links,
                       const std::vector<Vector3d>& points, double dt, double margin, double gain, std::string name) {
             checkNotNull(model.get(), "ConvexHull: model");
             return std::make_shared<ConvexHull>(model, links, points, dt, margin, gain, std::move(name));
           }),
           py::arg("model"), py::arg("links"), py::arg("points"), py::arg("dt"), py::arg("margin") = 0.0,
           py::arg("gain") = 1.0, py::arg("name") = "convex_hull")
      .def(
          "hull",
          [](const ConvexHull& h) {  // the first hullSize() vertices, as a k x 2 array
            Eigen::MatrixX2d out(h.hullSize(), 2);
            for (int i = 0; i < h.hullSize(); ++i) out.row(i) = h.hull()[static_cast<std::size_t>(i)].transpose();
            return out;
          },
          "Hull vertices (x, y, world), counter-clockwise, at the last update: a k x 2 array.")
      .def("hullSize", &ConvexHull::hullSize)
      .def("setMargin", &ConvexHull::setMargin, py::arg("margin"));
  m.attr("StaticStability") = m.attr("ConvexHull");  // the founding paper's name

  py::class_<JointLimits, Constraint, JointLimits::Ptr>(m, "JointLimits")
      .def(py::init([](const ModelPtr& model, double dt, double gain, std::string name) {
             checkNotNull(model.get(), "JointLimits: model");
             return std::make_shared<JointLimits>(model, dt, gain, std::move(name));
           }),
           py::arg("model"), py::arg("dt"), py::arg("gain") = 1.0, py::arg("name") = "joint_limits")
      .def("setLimits", &JointLimits::setLimits, py::arg("q_min"), py::arg("q_max"))
      .def("setGain", &JointLimits::setGain, py::arg("gain"))
      .def("setDt", &JointLimits::setDt, py::arg("dt"))
      .def("setAccelerationLimits", py::overload_cast<double>(&JointLimits::setAccelerationLimits), py::arg("a_max"),
           "Viability bounds: every joint can brake to a stop before its limit at a_max.")
      .def("setAccelerationLimits", py::overload_cast<CRef>(&JointLimits::setAccelerationLimits), py::arg("a_max"))
      .def("accelerationLimits", &JointLimits::accelerationLimits, kCopy)
      .def("setBoundCommand", &JointLimits::setBoundCommand, py::arg("on"),
           "Bound the integrated command instead of the model's (measured) configuration.")
      .def("boundsCommand", &JointLimits::boundsCommand)
      .def("command", &JointLimits::command, kCopy);

  py::class_<AccelerationLimits, Constraint, AccelerationLimits::Ptr>(
      m, "AccelerationLimits", "|v − v_prev| ≤ a_max·dt, yielding to the bounds it is built within (acceleration_limits.h).")
      .def(py::init([](const ModelPtr& model, double dt, double a_max, std::vector<Constraint::Ptr> within,
                       std::string name) {
             checkNotNull(model.get(), "AccelerationLimits: model");
             return std::make_shared<AccelerationLimits>(model, dt, a_max, std::move(within), std::move(name));
           }),
           py::arg("model"), py::arg("dt"), py::arg("a_max"), py::arg("within") = std::vector<Constraint::Ptr>{},
           py::arg("name") = "acceleration_limits")
      .def("setLimits", &AccelerationLimits::setLimits, py::arg("a_max"))
      .def("limits", &AccelerationLimits::limits, kCopy)
      .def("setPreviousSolution", &AccelerationLimits::setPreviousSolution, py::arg("x"))
      .def("previousSolution", &AccelerationLimits::previousSolution, kCopy)
      .def("exceeded", &AccelerationLimits::exceeded);

  py::class_<JerkLimits, Constraint, JerkLimits::Ptr>(m, "JerkLimits", "|Δv − Δv_prev| ≤ j_max·dt² (jerk_limits.h).")
      .def(py::init([](const ModelPtr& model, double dt, double j_max, std::vector<Constraint::Ptr> within,
                       std::string name) {
             checkNotNull(model.get(), "JerkLimits: model");
             return std::make_shared<JerkLimits>(model, dt, j_max, std::move(within), std::move(name));
           }),
           py::arg("model"), py::arg("dt"), py::arg("j_max"), py::arg("within") = std::vector<Constraint::Ptr>{},
           py::arg("name") = "jerk_limits")
      .def("setLimits", &JerkLimits::setLimits, py::arg("j_max"))
      .def("limits", &JerkLimits::limits, kCopy)
      .def("exceeded", &JerkLimits::exceeded);

  py::class_<VelocityLimits, Constraint, VelocityLimits::Ptr>(m, "VelocityLimits")
      .def(py::init([](const ModelPtr& model, double scale, std::string name) {
             checkNotNull(model.get(), "VelocityLimits: model");
             return std::make_shared<VelocityLimits>(model, scale, std::move(name));
           }),
           py::arg("model"), py::arg("scale") = 1.0, py::arg("name") = "velocity_limits")
      .def("setLimits", &VelocityLimits::setLimits, py::arg("v_max"))
      .def("limits", &VelocityLimits::limits, kCopy);

  py::class_<TorqueLimits, Constraint, TorqueLimits::Ptr>(
      m, "TorqueLimits", "Joint torques of the one-period inverse dynamics within the effort limits "
                         "(mot/constraints/velocity/torque_limits.h).")
      .def(py::init([](const ModelPtr& model, double dt, double scale, std::vector<std::string> links, std::string name,
                       bool require_urdf_limits) {
             checkNotNull(model.get(), "TorqueLimits: model");
             return std::make_shared<TorqueLimits>(model, dt, scale, std::move(links), std::move(name), require_urdf_limits);
           }),
           py::arg("model"), py::arg("dt"), py::arg("scale") = 1.0, py::arg("wrench_links") = std::vector<std::string>{},
           py::arg("name") = "torque_limits", py::arg("require_urdf_limits") = true)
      .def("setLimits", &TorqueLimits::setLimits, py::arg("limits"))
      .def("limits", &TorqueLimits::limits, kCopy)
      .def("setPreviousSolution", &TorqueLimits::setPreviousSolution, py::arg("x"))
      .def("previousSolution", &TorqueLimits::previousSolution, kCopy)
      .def("externalWrenchLinks", &TorqueLimits::externalWrenchLinks)
      .def("setExternalWrench", &TorqueLimits::setExternalWrench, py::arg("i"), py::arg("wrench"))
      .def("torque", [](const TorqueLimits& k, const Eigen::VectorXd& v) {
             if (v.size() != k.n()) throw std::invalid_argument("TorqueLimits.torque: v must have size nv");
             Eigen::VectorXd tau(v.size());
             k.torque(v, tau);
             return tau;
           }, py::arg("v"))
      .def("load", [](const TorqueLimits& k, const Eigen::VectorXd& v) {
             if (v.size() != k.n()) throw std::invalid_argument("TorqueLimits.load: v must have size nv");
             return k.load(v);
           }, py::arg("v"));
}

void bindForceConstraints(py::module_& m) {
  using namespace constraints::force;
  py::class_<Rectangle>(m, "Rectangle", "x_min, x_max, y_min, y_max (m, contact frame).")
      .def(py::init([](double x_min, double x_max, double y_min, double y_max) {
             return Rectangle{x_min, x_max, y_min, y_max};
           }),
           py::arg("x_min"), py::arg("x_max"), py::arg("y_min"), py::arg("y_max"))
      .def_readwrite("x_min", &Rectangle::x_min)
      .def_readwrite("x_max", &Rectangle::x_max)
      .def_readwrite("y_min", &Rectangle::y_min)
      .def_readwrite("y_max", &Rectangle::y_max);

  py::class_<CoP, Constraint, CoP::Ptr>(m, "CoP")
      .def(py::init([](const ContactsPtr& contacts, const Rectangle& r, std::string name) {
             checkNotNull(contacts.get(), "CoP: contacts");
             return std::make_shared<CoP>(contacts, r, std::move(name));
           }),
           py::arg("contacts"), py::arg("rectangle"), py::arg("name") = "cop")
      .def("setRectangle", &CoP::setRectangle, py::arg("link"), py::arg("rectangle"))
      .def(
          "rectangle",
          [](const CoP& c, int i) {
            if (i < 0 || i >= c.n() / 6) throw py::index_error("CoP.rectangle: contact index out of range");
            return c.rectangle(i);
          },
          py::arg("contact"));

  py::enum_<ConeLinearization>(m, "ConeLinearization")
      .value("Inscribed", ConeLinearization::Inscribed, "μ' = μ/√2: every admitted force is in the cone")
      .value("PerAxis", ConeLinearization::PerAxis, "μ' = μ: the pyramid containing the cone");

  py::class_<FrictionCones, Constraint, FrictionCones::Ptr>(m, "FrictionCones")
      .def(py::init([](const ContactsPtr& contacts, double mu, ConeLinearization lin, double f_min, std::string name) {
             checkNotNull(contacts.get(), "FrictionCones: contacts");
             return std::make_shared<FrictionCones>(contacts, mu, lin, f_min, std::move(name));
           }),
           py::arg("contacts"), py::arg("mu"), py::arg("linearization") = ConeLinearization::Inscribed,
           py::arg("min_normal_force") = 0.0, py::arg("name") = "friction_cones")
      .def(py::init([](const ContactsPtr& contacts, CRef mu, ConeLinearization lin, double f_min, std::string name) {
             checkNotNull(contacts.get(), "FrictionCones: contacts");
             return std::make_shared<FrictionCones>(contacts, mu, lin, f_min, std::move(name));
           }),
           py::arg("contacts"), py::arg("mu"), py::arg("linearization") = ConeLinearization::Inscribed,
           py::arg("min_normal_force") = 0.0, py::arg("name") = "friction_cones")
      .def("setFrictionCoefficient", &FrictionCones::setFrictionCoefficient, py::arg("mu"))
      .def("setWorldNormal", &FrictionCones::setWorldNormal, py::arg("normal"),
           "Every cone about this world direction (the ground's normal) instead of its link's z axis.")
      .def("frictionCoefficient", &FrictionCones::frictionCoefficient, kCopy)
      .def(
          "pyramidCoefficient",
          [](const FrictionCones& f, int i) {
            if (i < 0 || i >= f.frictionCoefficient().size())
              throw py::index_error("FrictionCones.pyramidCoefficient: contact index out of range");
            return f.pyramidCoefficient(i);
          },
          py::arg("contact"))
      .def("setMinimumNormalForce", &FrictionCones::setMinimumNormalForce, py::arg("f_min"))
      .def("linearization", &FrictionCones::linearization);

  py::class_<NormalTorque, Constraint, NormalTorque::Ptr>(m, "NormalTorque")
      .def(py::init([](const ContactsPtr& contacts, double X, double Y, double mu, std::string name) {
             checkNotNull(contacts.get(), "NormalTorque: contacts");
             return std::make_shared<NormalTorque>(contacts, X, Y, mu, std::move(name));
           }),
           py::arg("contacts"), py::arg("half_length_x"), py::arg("half_length_y"), py::arg("mu"),
           py::arg("name") = "normal_torque");

  py::class_<WrenchLimits, Constraint, WrenchLimits::Ptr>(m, "WrenchLimits")
      .def(py::init([](const ContactsPtr& contacts, double limit, std::string name) {
             checkNotNull(contacts.get(), "WrenchLimits: contacts");
             return std::make_shared<WrenchLimits>(contacts, limit, std::move(name));
           }),
           py::arg("contacts"), py::arg("limit"), py::arg("name") = "wrench_limits")
      .def(py::init([](const ContactsPtr& contacts, CRef lower, CRef upper, std::string name) {
             checkNotNull(contacts.get(), "WrenchLimits: contacts");
             return std::make_shared<WrenchLimits>(contacts, lower, upper, std::move(name));
           }),
           py::arg("contacts"), py::arg("lower"), py::arg("upper"), py::arg("name") = "wrench_limits")
      .def("setLimits", &WrenchLimits::setLimits, py::arg("link"), py::arg("lower"), py::arg("upper"));
}

}  // namespace

void bindConstraints(py::module_& root) {
  py::module_ m = root.def_submodule("constraints", "Constraints and their operators (mot::constraints).");
  bindBase(m);
  py::module_ velocity = m.def_submodule("velocity", "Velocity constraints, x = v (mot::constraints::velocity).");
  bindVelocity(velocity);
  py::module_ force = m.def_submodule("force", "Force constraints, x = the contact wrenches (mot::constraints::force).");
  bindForceConstraints(force);
}

}  // namespace mot::python

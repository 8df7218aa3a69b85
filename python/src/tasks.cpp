// mot.tasks, mot.tasks.velocity, mot.tasks.force: every task, with the soft-priority operators of
// mot/tasks/aggregated.h and mot/tasks/sub_task.h:  a + b,  w * a,  a % [rows].
// A, b, W, c are read-only views of the task's own matrices (they change at each update); references and
// errors are returned as copies (a later setReference does not change an array the user already holds).
#include "common.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/constant.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/force/wrench.h"
#include "mot/tasks/force/wrenches.h"
#include "mot/tasks/sub_task.h"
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

namespace mot::python {
namespace {

using tasks::Task;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using CRef = const Eigen::Ref<const VectorXd>&;
using model::Vector6d;
constexpr auto kView = py::return_value_policy::reference_internal;
constexpr auto kCopy = py::return_value_policy::copy;

py::object notImplemented() { return py::reinterpret_borrow<py::object>(Py_NotImplemented); }

// `a + b` is C++'s aggregate(a, b). Python holds both operands, so none is a temporary to splice: `a + b + c`
// nests (the same A, b, W as a flat sum); Aggregated([a, b, c]) is the flat one.
py::object add(const py::object& self, const py::object& other) {
  if (!py::isinstance<Task>(other)) return notImplemented();
  return py::cast(tasks::aggregate(self.cast<Task::Ptr>(), other.cast<Task::Ptr>()));
}

void bindTaskBase(py::module_& m) {
  py::class_<Task, Task::Ptr> c(m, "Task", "½‖A x − b‖²_W (+ cᵀx): the base of every task (mot/tasks/task.h).");
  c.def("name", &Task::name)
      .def("blocks", [](const Task& t) { return blocksToPython(t.blocks()); },
           "The blocks of x it acts on, [(name, size)]; [] means all of x (mot/common/blocks.h).")
      .def("rows", &Task::rows)
      .def("n", &Task::n)
      .def("update", &Task::update, "Updates the task and the tasks it is built from (after model.update()).")
      .def("updateNode", &Task::updateNode)
      .def("afterSolve", &Task::afterSolve, py::arg("x"), "The after-solve hook (AutoStack.afterSolve calls it).")
      .def("children", &Task::children)
      .def("A", &Task::A, kView)
      .def("b", &Task::b, kView)
      .def("W", &Task::W, kView)
      .def("c", &Task::c, kView)
      .def("hasLinearTerm", &Task::hasLinearTerm)
      .def("setWeight", py::overload_cast<double>(&Task::setWeight), py::arg("w"))
      .def("setWeight", py::overload_cast<const Eigen::Ref<const MatrixXd>&>(&Task::setWeight), py::arg("W"))
      .def("userWeight", &Task::userWeight, kView)
      .def_property("gain", &Task::lambda, &Task::setLambda,
                    "The gain λ (1/s) of b = ẋ_ref + λ e (C++ lambda() / setLambda(); `lambda` is a Python keyword).")
      .def("setLambda", &Task::setLambda, py::arg("gain"))
      .def("setActive", &Task::setActive, py::arg("active"))
      .def("isActive", &Task::isActive)
      .def("setActiveJointsMask", &Task::setActiveJointsMask, py::arg("mask"))
      .def("activeJointsMask", &Task::activeJointsMask)
      .def("computeCost", &Task::computeCost, py::arg("x"))
      .def("__repr__",
           [](const Task& t) {
             return "<mot task '" + t.name() + "' " + std::to_string(t.rows()) + "x" + std::to_string(t.n()) + ">";
           })
      // Math of Tasks (soft priority); / and << are added in stack.cpp.
      .def("__add__", &add, py::is_operator())
      .def(
          "__rmul__", [](const Task::Ptr& t, double w) { return tasks::scale(w, t); }, py::is_operator(),
          "w * task: a weighted view of the task (the task itself is unchanged).")
      .def(
          "__mod__", [](const Task::Ptr& t, std::vector<int> rows) { return std::make_shared<tasks::SubTask>(t, rows); },
          py::is_operator(), "task % [rows]: a SubTask.");
  // So that numpy scalars (np.float64(2) * task) defer to __rmul__ instead of trying to build an array.
  c.attr("__array_ufunc__") = py::none();

  py::class_<tasks::Constant, Task, tasks::Constant::Ptr>(m, "Constant")
      .def(py::init<std::string, const Eigen::Ref<const MatrixXd>&, CRef, CRef>(), py::arg("name"), py::arg("A"),
           py::arg("b"), py::arg("c") = VectorXd())
      .def("setA", &tasks::Constant::setA, py::arg("A"))
      .def("setB", &tasks::Constant::setB, py::arg("b"))
      .def("setC", &tasks::Constant::setC, py::arg("c"));
  py::class_<tasks::Aggregated, Task, tasks::Aggregated::Ptr>(m, "Aggregated")
      .def(py::init<std::vector<Task::Ptr>, std::string>(), py::arg("tasks"), py::arg("name") = "")
      .def("isFlattenable", &tasks::Aggregated::isFlattenable);
  py::class_<tasks::SubTask, Task, tasks::SubTask::Ptr>(m, "SubTask")
      .def(py::init<Task::Ptr, std::vector<int>, std::string>(), py::arg("task"), py::arg("rows"), py::arg("name") = "")
      .def("selectedRows", &tasks::SubTask::selectedRows);
}

void bindVelocity(py::module_& m) {
  using namespace tasks::velocity;
  py::class_<Cartesian, Task, Cartesian::Ptr>(m, "Cartesian")
      .def(py::init([](const ModelPtr& model, const std::string& distal, const std::string& base, std::string name) {
             checkNotNull(model.get(), "Cartesian: model");
             return std::make_shared<Cartesian>(model, distal, base, std::move(name));
           }),
           py::arg("model"), py::arg("distal_link"), py::arg("base_link") = "world", py::arg("name") = "")
      .def(
          "setReference",
          [](Cartesian& t, const Eigen::Matrix4d& T) { t.setReference(toIsometry(T, "Cartesian.setReference")); },
          py::arg("base_T_ref"))
      .def(
          "setReference",
          [](Cartesian& t, const Eigen::Matrix4d& T, const Vector6d& twist) {
            t.setReference(toIsometry(T, "Cartesian.setReference"), twist);
          },
          py::arg("base_T_ref"), py::arg("twist_ref"))
      .def("reference", [](const Cartesian& t) { return toMatrix(t.reference()); })
      .def("referenceTwist", &Cartesian::referenceTwist, kCopy)
      .def("resetReference", &Cartesian::resetReference)
      .def("setOffset", &Cartesian::setOffset, py::arg("offset"))
      .def("offset", &Cartesian::offset, kCopy)
      .def("setBodyFrame", &Cartesian::setBodyFrame, py::arg("body_frame"))
      .def("isBodyFrame", &Cartesian::isBodyFrame)
      .def("pose", [](const Cartesian& t) { return toMatrix(t.pose()); }, "The point frame's pose in the base frame.")
      .def("error", &Cartesian::error, kCopy)
      .def("link", &Cartesian::link)
      .def("baseLink", &Cartesian::baseLink)
      .def("commandedReference", [](const Cartesian& t) { return toMatrix(t.commandedReference()); });

  py::class_<CartesianAdmittance, Cartesian, CartesianAdmittance::Ptr>(
      m, "CartesianAdmittance", "Cartesian whose reference yields to a force-torque sensor (mot/tasks/velocity/cartesian_admittance.h).")
      .def(py::init([](const ModelPtr& model, const std::string& distal, const std::string& sensor,
                       double dt, const std::string& base, std::string name) {
             checkNotNull(model.get(), "CartesianAdmittance: model");
             return std::make_shared<CartesianAdmittance>(model, distal, sensor, dt, base, std::move(name));
           }),
           py::arg("model"), py::arg("distal_link"), py::arg("sensor_link"), py::arg("dt"),
           py::arg("base_link") = "world", py::arg("name") = "")
      .def("setCompliance", &CartesianAdmittance::setCompliance, py::arg("compliance"))
      .def("compliance", &CartesianAdmittance::compliance, kCopy)
      .def("setStiffness", &CartesianAdmittance::setStiffness, py::arg("stiffness"))
      .def("stiffness", &CartesianAdmittance::stiffness, kCopy)
      .def("setCutoffFrequency", &CartesianAdmittance::setCutoffFrequency, py::arg("hz"))
      .def("cutoffFrequency", &CartesianAdmittance::cutoffFrequency)
      .def("setWrenchReference", &CartesianAdmittance::setWrenchReference, py::arg("w_ref"))
      .def("setMeasuredWrench", &CartesianAdmittance::setMeasuredWrench, py::arg("w_sensor"))
      .def("measuredWrench", &CartesianAdmittance::measuredWrench, kCopy)
      .def("taskWrench", &CartesianAdmittance::taskWrench, kCopy)
      .def("displacement", &CartesianAdmittance::displacement, kCopy)
      .def("resetAdmittance", &CartesianAdmittance::resetAdmittance)
      .def("sensorName", &CartesianAdmittance::sensorName);

  py::class_<CoM, Task, CoM::Ptr>(m, "CoM")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "CoM: model");
             return std::make_shared<CoM>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "com")
      .def("setReference", py::overload_cast<const Vector3d&>(&CoM::setReference), py::arg("position"))
      .def("setReference", py::overload_cast<const Vector3d&, const Vector3d&>(&CoM::setReference),
           py::arg("position"), py::arg("velocity"))
      .def("reference", &CoM::reference, kCopy)
      .def("referenceVelocity", &CoM::referenceVelocity, kCopy)
      .def("resetReference", &CoM::resetReference)
      .def("actualPosition", &CoM::actualPosition, kCopy)
      .def("error", &CoM::error, kCopy);

  py::class_<Gaze, Task, Gaze::Ptr>(m, "Gaze")
      .def(py::init([](const ModelPtr& model, const std::string& link, const Vector3d& axis, std::string name) {
             checkNotNull(model.get(), "Gaze: model");
             return std::make_shared<Gaze>(model, link, axis, std::move(name));
           }),
           py::arg("model"), py::arg("link"), py::arg("axis") = Vector3d::UnitX(), py::arg("name") = "")
      .def("setTarget", &Gaze::setTarget, py::arg("target_world"))
      .def("target", &Gaze::target, kCopy)
      .def("direction", &Gaze::direction, kCopy)
      .def("error", &Gaze::error, kCopy);

  py::class_<LinearMomentum, Task, LinearMomentum::Ptr>(m, "LinearMomentum")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "LinearMomentum: model");
             return std::make_shared<LinearMomentum>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "linear_momentum")
      .def("setReference", &LinearMomentum::setReference, py::arg("P_ref"))
      .def("reference", &LinearMomentum::reference, kCopy);

  py::class_<AngularMomentum, Task, AngularMomentum::Ptr>(m, "AngularMomentum")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "AngularMomentum: model");
             return std::make_shared<AngularMomentum>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "angular_momentum")
      .def("setReference", &AngularMomentum::setReference, py::arg("L_ref"))
      .def("reference", &AngularMomentum::reference, kCopy);

  py::class_<Manipulability, Task, Manipulability::Ptr>(m, "Manipulability",
                                                        "NOTE: update() perturbs and restores the model.")
      .def(py::init([](const ModelPtr& model, const std::string& link, const std::string& base, std::string name) {
             checkNotNull(model.get(), "Manipulability: model");
             return std::make_shared<Manipulability>(model, link, base, std::move(name));
           }),
           py::arg("model"), py::arg("link"), py::arg("base_link") = "world", py::arg("name") = "")
      .def("manipulability", &Manipulability::manipulability)
      .def("gradient", &Manipulability::gradient, kCopy)
      .def("setStep", &Manipulability::setStep, py::arg("eps"));

  py::class_<MinimumAcceleration, Task, MinimumAcceleration::Ptr>(m, "MinimumAcceleration")
      .def(py::init<int, std::string>(), py::arg("n"), py::arg("name") = "minimum_acceleration")
      .def(py::init([](const ModelPtr& model, std::string name) {  // reads nv only: no reference kept
             checkNotNull(model.get(), "MinimumAcceleration: model");
             return std::make_shared<MinimumAcceleration>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "minimum_acceleration")
      .def("setPreviousSolution", &MinimumAcceleration::setPreviousSolution, py::arg("x"))
      .def("previousSolution", &MinimumAcceleration::previousSolution, kCopy);

  py::class_<MinimumEffort, Task, MinimumEffort::Ptr>(m, "MinimumEffort",
                                                      "NOTE: update() perturbs and restores the model.")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "MinimumEffort: model");
             return std::make_shared<MinimumEffort>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "minimum_effort")
      .def("effort", &MinimumEffort::effort)
      .def("gradient", &MinimumEffort::gradient, kCopy)
      .def("setStep", &MinimumEffort::setStep, py::arg("eps"));

  py::class_<MinimumVelocity, Task, MinimumVelocity::Ptr>(m, "MinimumVelocity")
      .def(py::init<int, std::string>(), py::arg("n"), py::arg("name") = "minimum_velocity")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "MinimumVelocity: model");
             return std::make_shared<MinimumVelocity>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "minimum_velocity");

  py::class_<Postural, Task, Postural::Ptr>(m, "Postural")
      .def(py::init([](const ModelPtr& model, std::string name, const std::string& coordinates) {
             checkNotNull(model.get(), "Postural: model");
             if (coordinates != "all" && coordinates != "joints")
               throw std::invalid_argument("Postural: coordinates must be 'all' or 'joints', got '" + coordinates + "'");
             return std::make_shared<Postural>(model, std::move(name),
                                        coordinates == "joints" ? Postural::Coordinates::Joints : Postural::Coordinates::All);
           }),
           py::arg("model"), py::arg("name") = "postural", py::arg("coordinates") = "all",
           "coordinates: 'all' (a floating base's 6 rows too, the default: OpenSoT's and the paper's task) or "
           "'joints' (the joints alone).")
      .def("coordinates", [](const Postural& p) { return p.coordinates() == Postural::Coordinates::Joints ? "joints" : "all"; })
      .def("setReference", py::overload_cast<CRef>(&Postural::setReference), py::arg("q_ref"))
      .def("setReference", py::overload_cast<CRef, CRef>(&Postural::setReference), py::arg("q_ref"), py::arg("v_ref"))
      .def("reference", &Postural::reference, kCopy)
      .def("referenceVelocity", &Postural::referenceVelocity, kCopy)
      .def("commandedReference", &Postural::commandedReference, kCopy)
      .def("error", &Postural::error, kCopy);

  py::class_<JointAdmittance, Postural, JointAdmittance::Ptr>(m, "JointAdmittance",
                                                            "Postural whose reference yields to external joint torques "
                                                            "(mot/tasks/velocity/joint_admittance.h).")
      .def(py::init([](const ModelPtr& model, double dt, std::string name, const std::string& coordinates,
                       const std::string& measurement) {
             checkNotNull(model.get(), "JointAdmittance: model");
             if (coordinates != "all" && coordinates != "joints")
               throw std::invalid_argument("JointAdmittance: coordinates must be 'all' or 'joints', got '" + coordinates + "'");
             if (measurement != "joint_torque" && measurement != "external_torque")
               throw std::invalid_argument("JointAdmittance: measurement must be 'joint_torque' or 'external_torque', got '" +
                                           measurement + "'");
             return std::make_shared<JointAdmittance>(model, dt, std::move(name),
                 coordinates == "joints" ? Postural::Coordinates::Joints : Postural::Coordinates::All,
                 measurement == "joint_torque" ? JointAdmittance::Measurement::JointTorque
                                               : JointAdmittance::Measurement::ExternalTorque);
           }),
           py::arg("model"), py::arg("dt"), py::arg("name") = "joint_admittance", py::arg("coordinates") = "all",
           py::arg("measurement") = "joint_torque")
      .def("setCompliance", &JointAdmittance::setCompliance, py::arg("compliance"))
      .def("compliance", &JointAdmittance::compliance, kCopy)
      .def("setStiffness", &JointAdmittance::setStiffness, py::arg("stiffness"))
      .def("stiffness", &JointAdmittance::stiffness, kCopy)
      .def("setCutoffFrequency", &JointAdmittance::setCutoffFrequency, py::arg("hz"))
      .def("cutoffFrequency", &JointAdmittance::cutoffFrequency)
      .def("setTorqueReference", &JointAdmittance::setTorqueReference, py::arg("tau_ref"))
      .def("setMeasuredTorque", &JointAdmittance::setMeasuredTorque, py::arg("tau"))
      .def("measuredTorque", &JointAdmittance::measuredTorque, kCopy)
      .def("externalTorque", &JointAdmittance::externalTorque, kCopy)
      .def("displacement", &JointAdmittance::displacement, kCopy)
      .def("resetAdmittance", &JointAdmittance::resetAdmittance);
}

void bindForceTasks(py::module_& m) {
  using namespace tasks::force;
  py::class_<CoM, Task, CoM::Ptr>(m, "CoM", "Centroidal dynamics the contact wrenches must realise.")
      .def(py::init([](const ContactsPtr& contacts, std::string name) {
             checkNotNull(contacts.get(), "force.CoM: contacts");
             return std::make_shared<CoM>(contacts, std::move(name));
           }),
           py::arg("contacts"), py::arg("name") = "force_com")
      .def("setAccelerationReference", &CoM::setAccelerationReference, py::arg("acceleration"))
      .def("setReference", &CoM::setReference, py::arg("position"), py::arg("velocity") = Vector3d::Zero())
      .def("setGains", &CoM::setGains, py::arg("kp"), py::arg("kd"))
      .def("setAngularMomentumRateReference", &CoM::setAngularMomentumRateReference, py::arg("rate"))
      .def("desiredAcceleration", &CoM::desiredAcceleration, kCopy);

  py::class_<Wrench, Task, Wrench::Ptr>(m, "Wrench")
      .def(py::init([](const ContactsPtr& contacts, const std::string& link, std::string name) {
             checkNotNull(contacts.get(), "force.Wrench: contacts");
             return std::make_shared<Wrench>(contacts, link, std::move(name));
           }),
           py::arg("contacts"), py::arg("link"), py::arg("name") = "")
      .def("setReference", &Wrench::setReference, py::arg("wrench"))
      .def("reference", &Wrench::reference, kCopy);

  py::class_<Wrenches, Task, std::shared_ptr<Wrenches>>(m, "Wrenches")
      .def(py::init([](const ContactsPtr& contacts, std::string name) {
             checkNotNull(contacts.get(), "force.Wrenches: contacts");
             return std::make_shared<Wrenches>(contacts, std::move(name));
           }),
           py::arg("contacts"), py::arg("name") = "wrenches")
      .def("setReference", py::overload_cast<CRef>(&Wrenches::setReference), py::arg("wrenches"))
      .def("setReference", py::overload_cast<std::string_view, CRef>(&Wrenches::setReference), py::arg("link"),
           py::arg("wrench"))
      .def("reference", &Wrenches::reference, kCopy);

  py::class_<Regularization, Wrenches, std::shared_ptr<Regularization>>(m, "Regularization")
      .def(py::init([](const ContactsPtr& contacts, double weight, std::string name) {
             checkNotNull(contacts.get(), "force.Regularization: contacts");
             return std::make_shared<Regularization>(contacts, weight, std::move(name));
           }),
           py::arg("contacts"), py::arg("weight") = 1e-3, py::arg("name") = "wrench_regularization");
}

}  // namespace

void bindTasks(py::module_& root) {
  py::module_ m = root.def_submodule("tasks", "Tasks and the soft-priority operators (mot::tasks).");
  bindTaskBase(m);
  py::module_ velocity = m.def_submodule("velocity", "Velocity tasks, x = v (mot::tasks::velocity).");
  bindVelocity(velocity);
  py::module_ force = m.def_submodule("force", "Force tasks, x = the contact wrenches (mot::tasks::force).");
  bindForceTasks(force);
}

}  // namespace mot::python

// The acceleration level in Python: mot.stack.Layout (x's named blocks, placement), mot.tasks.acceleration
// (Postural, Cartesian, CoM, Contact, AngularMomentum, DynamicFeasibility), mot.constraints.acceleration
// (TorqueLimits, JointLimits, VelocityLimits) and
// mot.dynamics.InverseDynamics. Each C++ object shares the ownership of its model and Contacts itself
// (mot/common/shared_ref.h).
#include "common.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/acceleration/velocity_limits.h"
#include "mot/dynamics/inverse_dynamics.h"
#include "mot/stack/layout.h"
#include "mot/tasks/acceleration/angular_momentum.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/contact.h"
#include "mot/tasks/acceleration/dynamic_feasibility.h"
#include "mot/tasks/acceleration/gaze.h"
#include "mot/tasks/acceleration/postural.h"

namespace mot::python {

namespace {

using Eigen::VectorXd;
using CRef = const Eigen::Ref<const VectorXd>&;
constexpr auto kCopy = py::return_value_policy::copy;

Blocks blocksFromPython(const std::vector<std::pair<std::string, int>>& pairs) {
  Blocks blocks;
  for (const auto& [name, size] : pairs) blocks.push_back({name, size});
  return blocks;
}

void bindLayout(py::module_& stack) {
  using stack::Layout;
  py::class_<Layout>(stack, "Layout", "x as named blocks, and the placement of tasks on them (mot/stack/layout.h).")
      .def(py::init([](const std::vector<std::pair<std::string, int>>& blocks) { return Layout(blocksFromPython(blocks)); }),
           py::arg("blocks"), "Blocks [(name, size)] in column order.")
      .def_static("velocity", [](const ModelPtr& m) { checkNotNull(m.get(), "Layout.velocity: model"); return Layout::velocity(*m); },
                  py::arg("model"))
      .def_static("forces", [](const ContactsPtr& c) { checkNotNull(c.get(), "Layout.forces: contacts"); return Layout::forces(*c); },
                  py::arg("contacts"))
      .def_static("inverseDynamics",
                  [](const ModelPtr& m, const ContactsPtr& c) {
                    checkNotNull(m.get(), "Layout.inverseDynamics: model");
                    checkNotNull(c.get(), "Layout.inverseDynamics: contacts");
                    return Layout::inverseDynamics(*m, *c);
                  },
                  py::arg("model"), py::arg("contacts"))
      .def("n", &Layout::n)
      .def("blocks", [](const Layout& l) { return blocksToPython(l.blocks()); })
      .def("has", &Layout::has, py::arg("name"))
      .def("offset", &Layout::offset, py::arg("name"))
      .def("size", &Layout::size, py::arg("name"))
      .def("segment",
           [](const Layout& l, const VectorXd& x, const std::string& name) {
             if (x.size() != l.n())
               throw std::invalid_argument("Layout.segment: x has size " + std::to_string(x.size()) + ", expected " +
                                           std::to_string(l.n()));
             return VectorXd(x.segment(l.offset(name), l.size(name)));
           },
           py::arg("x"), py::arg("name"))
      .def("variableNames", [](const Layout& l, const ModelPtr& m) { return l.variableNames(m.get()); },
           py::arg("model") = ModelPtr())
      .def("place", py::overload_cast<const tasks::Task::Ptr&>(&Layout::place, py::const_), py::arg("task"))
      .def("place", py::overload_cast<const constraints::Constraint::Ptr&>(&Layout::place, py::const_),
           py::arg("constraint"))
      .def("__call__", py::overload_cast<const tasks::Task::Ptr&>(&Layout::place, py::const_), py::arg("task"))
      .def("__call__", py::overload_cast<const constraints::Constraint::Ptr&>(&Layout::place, py::const_),
           py::arg("constraint"));
}

void bindAccelerationTasks(py::module_ m) {
  namespace acc = tasks::acceleration;
  using tasks::Task;
  py::class_<acc::AccelerationTask, Task, std::shared_ptr<acc::AccelerationTask>>(m, "AccelerationTask")
      .def("kp", &acc::AccelerationTask::kp)
      .def("kd", &acc::AccelerationTask::kd)
      .def("setGains", py::overload_cast<double>(&acc::AccelerationTask::setGains), py::arg("kp"))
      .def("setGains", py::overload_cast<double, double>(&acc::AccelerationTask::setGains), py::arg("kp"), py::arg("kd"));
  py::class_<acc::Postural, acc::AccelerationTask, acc::Postural::Ptr>(m, "Postural")
      .def(py::init([](const ModelPtr& model, std::string name, const std::string& coordinates) {
             checkNotNull(model.get(), "acceleration.Postural: model");
             if (coordinates != "all" && coordinates != "joints")
               throw std::invalid_argument("acceleration.Postural: coordinates must be 'all' or 'joints', got '" + coordinates + "'");
             return std::make_shared<acc::Postural>(model, std::move(name),
                                             coordinates == "all" ? acc::Postural::Coordinates::All
                                                                  : acc::Postural::Coordinates::Joints);
           }),
           py::arg("model"), py::arg("name") = "postural", py::arg("coordinates") = "joints")
      .def("setReference", py::overload_cast<CRef>(&acc::Postural::setReference), py::arg("q_ref"))
      .def("setReference", py::overload_cast<CRef, CRef, CRef>(&acc::Postural::setReference), py::arg("q_ref"),
           py::arg("v_ref"), py::arg("a_ref"))
      .def("reference", &acc::Postural::reference, kCopy)
      .def("error", &acc::Postural::error, kCopy);
  py::class_<acc::Cartesian, acc::AccelerationTask, acc::Cartesian::Ptr>(m, "Cartesian")
      .def(py::init([](const ModelPtr& model, const std::string& link, const std::string& base_link, std::string name) {
             checkNotNull(model.get(), "acceleration.Cartesian: model");
             return std::make_shared<acc::Cartesian>(model, link, base_link, std::move(name));
           }),
           py::arg("model"), py::arg("link"), py::arg("base_link") = "world", py::arg("name") = "")
      .def("setReference", [](acc::Cartesian& t, const Eigen::Matrix4d& T) { t.setReference(toIsometry(T, "acceleration.Cartesian.setReference")); },
           py::arg("pose"))
      .def("setReference",
           [](acc::Cartesian& t, const Eigen::Matrix4d& T, const model::Vector6d& twist, const model::Vector6d& acc) {
             t.setReference(toIsometry(T, "acceleration.Cartesian.setReference"), twist, acc);
           },
           py::arg("pose"), py::arg("twist"), py::arg("acceleration"))
      .def("reference", [](const acc::Cartesian& t) { return toMatrix(t.reference()); })
      .def("resetReference", &acc::Cartesian::resetReference)
      .def("setOffset", &acc::Cartesian::setOffset, py::arg("offset"))
      .def("offset", &acc::Cartesian::offset, kCopy)
      .def("setBodyFrame", &acc::Cartesian::setBodyFrame, py::arg("body_frame"))
      .def("isBodyFrame", &acc::Cartesian::isBodyFrame)
      .def("pose", [](const acc::Cartesian& t) { return toMatrix(t.pose()); }, "The point frame's pose in the base frame.")
      .def("link", &acc::Cartesian::link)
      .def("baseLink", &acc::Cartesian::baseLink, "−1 for the world.")
      .def("error", &acc::Cartesian::error, kCopy);
  py::class_<acc::CoM, acc::AccelerationTask, acc::CoM::Ptr>(m, "CoM")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "acceleration.CoM: model");
             return std::make_shared<acc::CoM>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "com")
      .def("setReference", py::overload_cast<const Eigen::Vector3d&>(&acc::CoM::setReference), py::arg("position"))
      .def("setReference",
           py::overload_cast<const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&>(&acc::CoM::setReference),
           py::arg("position"), py::arg("velocity"), py::arg("acceleration"))
      .def("reference", &acc::CoM::reference, kCopy)
      .def("error", &acc::CoM::error, kCopy);
  py::class_<acc::Contact, acc::AccelerationTask, acc::Contact::Ptr>(m, "Contact")
      .def(py::init([](const ModelPtr& model, const std::string& link, force::ContactType type, std::string name) {
             checkNotNull(model.get(), "acceleration.Contact: model");
             return std::make_shared<acc::Contact>(model, link, type, std::move(name));
           }),
           py::arg("model"), py::arg("link"), py::arg("type") = force::ContactType::Surface, py::arg("name") = "");
  py::class_<acc::Gaze, acc::AccelerationTask, acc::Gaze::Ptr>(m, "Gaze", "A link's axis pointed at a target (mot/tasks/acceleration/gaze.h).")
      .def(py::init([](const ModelPtr& model, const std::string& link, const Eigen::Vector3d& axis, std::string name) {
             checkNotNull(model.get(), "acceleration.Gaze: model");
             return std::make_shared<acc::Gaze>(model, link, axis, std::move(name));
           }),
           py::arg("model"), py::arg("link"), py::arg("axis") = Eigen::Vector3d::UnitX().eval(), py::arg("name") = "")
      .def("setTarget", &acc::Gaze::setTarget, py::arg("target"))
      .def("target", &acc::Gaze::target, kCopy)
      .def("axis", &acc::Gaze::axis, kCopy)
      .def("direction", &acc::Gaze::direction, kCopy)
      .def("directionRate", &acc::Gaze::directionRate, kCopy)
      .def("error", &acc::Gaze::error, kCopy)
      .def("link", &acc::Gaze::link);
  py::class_<acc::AngularMomentum, acc::AccelerationTask, acc::AngularMomentum::Ptr>(m, "AngularMomentum")
      .def(py::init([](const ModelPtr& model, std::string name) {
             checkNotNull(model.get(), "acceleration.AngularMomentum: model");
             return std::make_shared<acc::AngularMomentum>(model, std::move(name));
           }),
           py::arg("model"), py::arg("name") = "angular_momentum")
      .def("setReference", &acc::AngularMomentum::setReference, py::arg("L_ref"),
           py::arg("L_rate") = Eigen::Vector3d::Zero().eval())
      .def("bias", &acc::AngularMomentum::bias, kCopy);
  py::class_<acc::DynamicFeasibility, Task, acc::DynamicFeasibility::Ptr>(m, "DynamicFeasibility")
      .def(py::init([](const ModelPtr& model, const ContactsPtr& contacts, std::string name) {
             checkNotNull(model.get(), "DynamicFeasibility: model");
             checkNotNull(contacts.get(), "DynamicFeasibility: contacts");
             return std::make_shared<acc::DynamicFeasibility>(model, contacts, std::move(name));
           }),
           py::arg("model"), py::arg("contacts"), py::arg("name") = "dynamics");
}

void bindAccelerationConstraints(py::module_ m) {
  using constraints::acceleration::JointLimits;
  using constraints::acceleration::VelocityLimits;
  py::class_<JointLimits, constraints::Constraint, JointLimits::Ptr>(
      m, "JointLimits", "Position limits as viable bounds on q̈ (mot/constraints/acceleration/joint_limits.h).")
      .def(py::init([](const ModelPtr& model, double dt, double a_max, std::string name) {
             checkNotNull(model.get(), "acceleration.JointLimits: model");
             return std::make_shared<JointLimits>(model, dt, a_max, std::move(name));
           }),
           py::arg("model"), py::arg("dt"), py::arg("a_max"), py::arg("name") = "JointLimits")
      .def("accelerationLimits", &JointLimits::accelerationLimits, kCopy)
      .def("setLimits", &JointLimits::setLimits, py::arg("q_min"), py::arg("q_max"),
           "Limits other than the model's (size nq), e.g. a margin inside the URDF's.")
      .def("lowerLimits", &JointLimits::lowerLimits, kCopy)
      .def("upperLimits", &JointLimits::upperLimits, kCopy);
  py::class_<VelocityLimits, constraints::Constraint, VelocityLimits::Ptr>(
      m, "VelocityLimits", "Velocity limits as bounds on q̈ (mot/constraints/acceleration/velocity_limits.h).")
      .def(py::init([](const ModelPtr& model, double dt, double scale, std::string name) {
             checkNotNull(model.get(), "acceleration.VelocityLimits: model");
             return std::make_shared<VelocityLimits>(model, dt, scale, std::move(name));
           }),
           py::arg("model"), py::arg("dt"), py::arg("scale") = 1.0, py::arg("name") = "VelocityLimits");
  using constraints::acceleration::TorqueLimits;
  py::class_<TorqueLimits, constraints::Constraint, TorqueLimits::Ptr>(
      m, "TorqueLimits", "τ = S (M q̈ + h − Σ Jᵀw) within the effort limits (mot/constraints/acceleration/torque_limits.h).")
      .def(py::init([](const ModelPtr& model, const ContactsPtr& contacts, double scale, std::string name) {
             checkNotNull(model.get(), "acceleration.TorqueLimits: model");
             if (contacts) return std::make_shared<TorqueLimits>(model, contacts, scale, std::move(name));
             return std::make_shared<TorqueLimits>(model, scale, std::move(name));
           }),
           py::arg("model"), py::arg("contacts") = ContactsPtr(), py::arg("scale") = 1.0, py::arg("name") = "TorqueLimits")
      .def("setLimits", &TorqueLimits::setLimits, py::arg("tau_max"))
      .def("limits", &TorqueLimits::limits, kCopy);
}

void bindInverseDynamics(py::module_ m) {
  using dynamics::InverseDynamics;
  py::class_<InverseDynamics, std::shared_ptr<InverseDynamics>>(m, "InverseDynamics",
                                                              "τ = S (M q̈ + h − Σ Jᵀw) (mot/dynamics/inverse_dynamics.h).")
      .def(py::init([](const ModelPtr& model, const ContactsPtr& contacts) {
             checkNotNull(model.get(), "InverseDynamics: model");
             if (contacts) return std::make_shared<InverseDynamics>(model, contacts);
             return std::make_shared<InverseDynamics>(model);
           }),
           py::arg("model"), py::arg("contacts") = ContactsPtr())
      .def("compute", &InverseDynamics::compute, py::arg("qddot"), py::arg("wrenches"))
      .def("generalizedForces", &InverseDynamics::generalizedForces, kCopy)
      .def("torques", [](const InverseDynamics& id) { return VectorXd(id.torques()); })
      .def("baseResidual", [](const InverseDynamics& id) { return VectorXd(id.baseResidual()); })
      .def("relativeBaseResidual", &InverseDynamics::relativeBaseResidual);
}

}  // namespace

void bindDynamics(py::module_& root) {
  py::module_ stack = root.attr("stack").cast<py::module_>();
  bindLayout(stack);
  py::module_ tasks = root.attr("tasks").cast<py::module_>();
  bindAccelerationTasks(tasks.def_submodule("acceleration", "Acceleration tasks, block qddot (mot::tasks::acceleration)."));
  py::module_ constraints = root.attr("constraints").cast<py::module_>();
  bindAccelerationConstraints(
      constraints.def_submodule("acceleration", "Acceleration constraints (mot::constraints::acceleration)."));
  bindInverseDynamics(root.def_submodule("dynamics", "Torques from an acceleration-level solution (mot::dynamics)."));
}

}  // namespace mot::python

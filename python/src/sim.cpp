// mot.sim: the MuJoCo simulation of mot/sim/simulator.h (Box, Plane, World, Options, Simulator) and its
// SimulationError (a RuntimeError naming the time and the joint). Poses are 4 x 4 homogeneous matrices.
#include "common.h"
#include "mot/sim/simulator.h"

namespace mot::python {

void bindSim(py::module_& root) {
  using namespace mot::sim;
  py::module_ m = root.def_submodule("sim", "The robot in MuJoCo's physics, position-servoed (mot::sim).");
  py::register_exception<SimulationError>(m, "SimulationError", PyExc_RuntimeError);

  py::class_<Box>(m, "Box", "A box obstacle: full extents (m), pose of its centre (4 x 4).")
      .def(py::init([](std::string name, const Eigen::Vector3d& size, const Eigen::Matrix4d& pose, double friction) {
             return Box{std::move(name), size, toIsometry(pose, "Box"), friction};
           }),
           py::arg("name"), py::arg("size"), py::arg("pose") = Eigen::Matrix4d::Identity(), py::arg("friction") = 1.0)
      .def_readwrite("name", &Box::name)
      .def_readwrite("size", &Box::size)
      .def_readwrite("friction", &Box::friction)
      .def_property(
          "pose", [](const Box& b) { return toMatrix(b.pose); },
          [](Box& b, const Eigen::Matrix4d& M) { b.pose = toIsometry(M, "Box.pose"); });
  py::class_<Plane>(m, "Plane", "An infinite plane: the xy-plane of its pose (4 x 4).")
      .def(py::init([](std::string name, const Eigen::Matrix4d& pose, double friction) {
             return Plane{std::move(name), toIsometry(pose, "Plane"), friction};
           }),
           py::arg("name"), py::arg("pose") = Eigen::Matrix4d::Identity(), py::arg("friction") = 1.0)
      .def_readwrite("name", &Plane::name)
      .def_readwrite("friction", &Plane::friction);
  py::class_<World>(m, "World")
      .def(py::init<>())
      .def_readwrite("ground", &World::ground)
      .def_readwrite("ground_height", &World::ground_height, "m; NaN: the robot's lowest point at reset()")
      .def_readwrite("ground_friction", &World::ground_friction)
      .def_readwrite("boxes", &World::boxes)
      .def_readwrite("planes", &World::planes);
  py::enum_<Actuation>(m, "Actuation")
      .value("Servo", Actuation::Servo, "position servos (setReference)")
      .value("Torque", Actuation::Torque, "torque motors (setTorque)");
  py::enum_<Cone>(m, "Cone").value("Pyramidal", Cone::Pyramidal).value("Elliptic", Cone::Elliptic);
  py::class_<Options>(m, "Options")
      .def(py::init<>())
      .def_readwrite("actuation", &Options::actuation)
      .def_readwrite("cone", &Options::cone)
      .def_readwrite("noslip_iterations", &Options::noslip_iterations)
      .def_readwrite("dt", &Options::dt)
      .def_readwrite("substeps", &Options::substeps)
      .def_readwrite("world", &Options::world)
      .def_readwrite("contact_links", &Options::contact_links)
      .def_readwrite("foot_size", &Options::foot_size)
      .def_readwrite("foot_thickness", &Options::foot_thickness)
      .def_readwrite("kp", &Options::kp)
      .def_readwrite("kd", &Options::kd)
      .def_readwrite("armature", &Options::armature)
      .def_readwrite("friction", &Options::friction)
      .def_readwrite("self_collision", &Options::self_collision)
      .def_readwrite("max_velocity", &Options::max_velocity)
      .def_readwrite("ft_sensors", &Options::ft_sensors);

  py::class_<Simulator>(m, "Simulator",
                        "MuJoCo scene of a URDF with position servos; q, v in the control model's layout.")
      .def(py::init([](const std::string& urdf, const Options& options, const ModelPtr& control,
                       const model::LoadOptions& load) {
             checkNotNull(control.get(), "Simulator: control model");
             return std::make_unique<Simulator>(urdf, load, options, *control);
           }),
           py::arg("urdf"), py::arg("options"), py::arg("model"), py::arg("load_options") = model::LoadOptions{})
      .def("reset", &Simulator::reset, py::arg("q0"))
      .def("setReference", &Simulator::setReference, py::arg("q_ref"), py::arg("v_ref"))
      .def("setTorque", &Simulator::setTorque, py::arg("tau"), "Torque actuation: the motors' torques (size nv).")
      .def("step", &Simulator::step, "One control period; raises SimulationError on divergence.")
      .def("time", &Simulator::time)
      .def("dt", &Simulator::dt)
      .def("q", &Simulator::q, py::return_value_policy::copy)
      .def("v", &Simulator::v, py::return_value_policy::copy)
      .def("jointTorque", &Simulator::jointTorque, py::return_value_policy::copy)
      .def("positionReference", &Simulator::positionReference, py::return_value_policy::copy)
      .def("contacts", &Simulator::contacts)
      .def("contactLink", &Simulator::contactLink, py::arg("i"))
      .def("contactWrench", [](const Simulator& s, int i) {
             if (i < 0 || i >= s.contacts()) throw py::index_error("Simulator.contactWrench: no contact " + std::to_string(i));
             return Eigen::VectorXd(s.contactWrench(i));
           }, py::arg("i"), "[f ; τ] the world exerts on contact link i, in its frame, at its origin.")
      .def("inContact", [](const Simulator& s, int i) {
             if (i < 0 || i >= s.contacts()) throw py::index_error("Simulator.inContact: no contact " + std::to_string(i));
             return s.inContact(i);
           }, py::arg("i"))
      .def("contactPose", [](const Simulator& s, int i) {
             if (i < 0 || i >= s.contacts()) throw py::index_error("Simulator.contactPose: no contact " + std::to_string(i));
             return toMatrix(s.contactPose(i));
           }, py::arg("i"))
      .def("forceTorqueSensors", &Simulator::forceTorqueSensors)
      .def("forceTorqueSensorLink", [](const Simulator& s, int i) {
             if (i < 0 || i >= s.forceTorqueSensors()) throw py::index_error("Simulator.forceTorqueSensorLink: no sensor " + std::to_string(i));
             return s.forceTorqueSensorLink(i);
           }, py::arg("i"))
      .def("forceTorque", [](const Simulator& s, int i) {
             if (i < 0 || i >= s.forceTorqueSensors()) throw py::index_error("Simulator.forceTorque: no sensor " + std::to_string(i));
             return Eigen::VectorXd(s.forceTorque(i));
           }, py::arg("i"), "[f ; τ] the sensor link's side exerts on its parent, in the link's frame, at its origin.")
      .def("setExternalWrench", &Simulator::setExternalWrench, py::arg("link"), py::arg("wrench"),
           "A wrench on a link (world axes, about its origin), applied until changed.")
      .def("clearExternalWrenches", &Simulator::clearExternalWrenches)
      .def("groundHeight", &Simulator::groundHeight)
      .def("mjcf", &Simulator::mjcf)
      .def("skippedMeshes", &Simulator::skippedMeshes);
}

}  // namespace mot::python

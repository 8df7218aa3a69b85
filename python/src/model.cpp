// mot.model: ModelInterface, loadModel, LoadOptions, the SRDF, the MuJoCo backend.
// Queries return new numpy arrays (the C++ out-parameters become return values); the limits and the state are
// read-only views of the model's own vectors. A link is given by id (fast: resolve once with linkId) or by name.
#include <map>
#include <optional>

#include "common.h"
#include "mot/model/mujoco/mujoco_model.h"
#include "mot/model/srdf.h"

namespace mot::python {
namespace {

using model::ModelInterface;
using model::Vector6d;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using CRef = const Eigen::Ref<const VectorXd>&;
constexpr auto kView = py::return_value_policy::reference_internal;

MatrixXd jacobian(const ModelInterface& m, int link) {
  MatrixXd J(6, m.nv());
  m.getJacobian(link, J);
  return J;
}

void bindSrdf(py::module_& m) {
  py::class_<model::SrdfChain>(m, "SrdfChain")
      .def_readonly("base_link", &model::SrdfChain::base_link)
      .def_readonly("tip_link", &model::SrdfChain::tip_link);
  py::class_<model::SrdfGroup>(m, "SrdfGroup")
      .def_readonly("name", &model::SrdfGroup::name)
      .def_readonly("links", &model::SrdfGroup::links)
      .def_readonly("joints", &model::SrdfGroup::joints)
      .def_readonly("subgroups", &model::SrdfGroup::subgroups)
      .def_readonly("chains", &model::SrdfGroup::chains);
  py::class_<model::SrdfGroupState>(m, "SrdfGroupState")
      .def_readonly("name", &model::SrdfGroupState::name)
      .def_readonly("group", &model::SrdfGroupState::group)
      .def_readonly("joint_values", &model::SrdfGroupState::joint_values);
  py::class_<model::SrdfVirtualJoint>(m, "SrdfVirtualJoint")
      .def_readonly("name", &model::SrdfVirtualJoint::name)
      .def_readonly("type", &model::SrdfVirtualJoint::type)
      .def_readonly("parent_frame", &model::SrdfVirtualJoint::parent_frame)
      .def_readonly("child_link", &model::SrdfVirtualJoint::child_link);
  py::class_<model::Srdf>(m, "Srdf")
      .def_readonly("robot_name", &model::Srdf::robot_name)
      .def_readonly("groups", &model::Srdf::groups)
      .def_readonly("group_states", &model::Srdf::group_states)
      .def_readonly("virtual_joints", &model::Srdf::virtual_joints)
      .def_readonly("disabled_collisions", &model::Srdf::disabled_collisions)
      .def("findGroup", &model::Srdf::findGroup, py::arg("name"), kView, "The group of that name, or None.");
  m.def("parseSrdfFile", &model::parseSrdfFile, py::arg("path"));
  m.def("parseSrdfString", &model::parseSrdfString, py::arg("text"), py::arg("origin") = "<string>");
}

void bindModelInterface(py::module_& m) {
  py::class_<ModelInterface, ModelPtr> c(m, "ModelInterface",
                                         "The robot model (see mot/model/model_interface.h for the conventions).");
  // sizes and names
  c.def("nq", &ModelInterface::nq)
      .def("nv", &ModelInterface::nv)
      .def("nu", &ModelInterface::nu)
      .def("isFloatingBase", &ModelInterface::isFloatingBase)
      .def("name", &ModelInterface::name)
      .def("linkNames", &ModelInterface::linkNames)
      .def("jointNames", &ModelInterface::jointNames)
      .def("linkId", &ModelInterface::linkId, py::arg("link"))
      .def("jointIndexQ", &ModelInterface::jointIndexQ, py::arg("joint"))
      .def("jointIndexV", &ModelInterface::jointIndexV, py::arg("joint"))
      .def(
          "jointNameOfV",
          [](const ModelInterface& self, int i) {
            if (i < 0 || i >= self.nv()) throw py::index_error("jointNameOfV: index out of range");
            return self.jointNameOfV(i);
          },
          py::arg("i"), "Name of v coordinate i (a floating base's: base_x … base_wz).")
      .def("qNames", &ModelInterface::qNames, "Names of the nq coordinates (a floating base's: base_x … base_qz).")
      .def("vNames", &ModelInterface::vNames, "Names of the nv coordinates (a floating base's: base_x … base_wz).");
  // limits and SRDF: read-only views, valid while the model lives
  c.def("qMin", &ModelInterface::qMin, kView)
      .def("qMax", &ModelInterface::qMax, kView)
      .def("vMax", &ModelInterface::vMax, kView)
      .def("effortMax", &ModelInterface::effortMax, kView)
      .def("jointDamping", &ModelInterface::jointDamping, kView,
           "Viscous joint damping D (nv; N m s/rad): the motors supply D v (mot/dynamics/inverse_dynamics.h)")
      .def("srdf", &ModelInterface::srdf, kView)
      .def("loadWarnings", &ModelInterface::loadWarnings,
           "What loading the files accepted with a warning (an SRDF entry skipped, an inertia bounded), one line each.")
      .def("forceTorqueSensors", &ModelInterface::forceTorqueSensors,
           "Force-torque sensor links (the SRDF group force_torque_sensors).");
  // state
  c.def("setJointPosition", &ModelInterface::setJointPosition, py::arg("q"))
      .def("setJointVelocity", &ModelInterface::setJointVelocity, py::arg("v"))
      .def("getJointPosition", &ModelInterface::getJointPosition, kView)
      .def("getJointVelocity", &ModelInterface::getJointVelocity, kView)
      .def("update", &ModelInterface::update);
  // kinematics: poses are 4 x 4 homogeneous matrices
  c.def(
       "getPose",
       [](const ModelInterface& self, int link) {
         Eigen::Isometry3d T;
         self.getPose(link, T);
         return toMatrix(T);
       },
       py::arg("link"))
      .def(
          "getPose",
          [](const ModelInterface& self, int link, int base) {
            Eigen::Isometry3d T;
            self.getPose(link, base, T);
            return toMatrix(T);
          },
          py::arg("link"), py::arg("base"))
      .def(
          "getPose", [](const ModelInterface& self, const std::string& link) { return toMatrix(self.getPose(link)); },
          py::arg("link"))
      .def(
          "getPose",
          [](const ModelInterface& self, const std::string& link, const std::string& base) {
            return toMatrix(self.getPose(link, base));
          },
          py::arg("link"), py::arg("base"))
      .def("getJacobian", &jacobian, py::arg("link"), "6 x nv, [linear; angular], world-aligned.")
      .def(
          "getJacobian", [](const ModelInterface& self, const std::string& link) { return self.getJacobian(link); },
          py::arg("link"))
      .def(
          "getJacobian",
          [](const ModelInterface& self, int link, const Eigen::Vector3d& offset) {
            MatrixXd J(6, self.nv());
            self.getJacobian(link, offset, J);
            return J;
          },
          py::arg("link"), py::arg("offset"))
      .def(
          "getJacobian",
          [](const ModelInterface& self, const std::string& link, const Eigen::Vector3d& offset) {
            MatrixXd J(6, self.nv());
            self.getJacobian(self.linkId(link), offset, J);
            return J;
          },
          py::arg("link"), py::arg("offset"))
      .def(
          "getRelativeJacobian",
          [](const ModelInterface& self, int link, int base) {
            MatrixXd J(6, self.nv());
            self.getRelativeJacobian(link, base, J);
            return J;
          },
          py::arg("link"), py::arg("base"))
      .def(
          "getRelativeJacobian",
          [](const ModelInterface& self, const std::string& link, const std::string& base) {
            MatrixXd J(6, self.nv());
            self.getRelativeJacobian(self.linkId(link), self.linkId(base), J);
            return J;
          },
          py::arg("link"), py::arg("base"))
      .def(
          "getTwist",
          [](const ModelInterface& self, int link) {
            Vector6d t;
            self.getTwist(link, t);
            return t;
          },
          py::arg("link"))
      .def(
          "getRelativeTwist",
          [](const ModelInterface& self, int link, int base) {
            Vector6d t;
            self.getRelativeTwist(link, base, t);
            return t;
          },
          py::arg("link"), py::arg("base"))
      .def(
          "getJdotTimesV",
          [](const ModelInterface& self, int link) {
            Vector6d a;
            self.getJdotTimesV(link, a);
            return a;
          },
          py::arg("link"));
  // centre of mass
  c.def("getMass", &ModelInterface::getMass)
      .def("getCOM",
           [](const ModelInterface& self) {
             Eigen::Vector3d x;
             self.getCOM(x);
             return x;
           })
      .def("getCOMJacobian",
           [](const ModelInterface& self) {
             MatrixXd J(3, self.nv());
             self.getCOMJacobian(J);
             return J;
           })
      .def("getCOMVelocity",
           [](const ModelInterface& self) {
             Eigen::Vector3d x;
             self.getCOMVelocity(x);
             return x;
           })
      .def("getCOMJdotTimesV", [](const ModelInterface& self) {
        Eigen::Vector3d x;
        self.getCOMJdotTimesV(x);
        return x;
      });
  // dynamics
  c.def("getInertiaMatrix",
        [](const ModelInterface& self) {
          MatrixXd M(self.nv(), self.nv());
          self.getInertiaMatrix(M);
          return M;
        })
      .def("getNonlinearTerms",
           [](const ModelInterface& self) {
             VectorXd h(self.nv());
             self.getNonlinearTerms(h);
             return h;
           })
      .def("getGravity",
           [](const ModelInterface& self) {
             VectorXd g(self.nv());
             self.getGravity(g);
             return g;
           })
      .def("getCentroidalMomentumMatrix",
           [](const ModelInterface& self) {
             MatrixXd A(6, self.nv());
             self.getCentroidalMomentumMatrix(A);
             return A;
           })
      .def("getCentroidalMomentum",
           [](const ModelInterface& self) {
             Vector6d h;
             self.getCentroidalMomentum(h);
             return h;
           })
      .def("gravityVector", &ModelInterface::gravityVector, kView);
  // configuration space
  c.def("neutral",
        [](const ModelInterface& self) {
          VectorXd q(self.nq());
          self.neutral(q);
          return q;
        })
      .def(
          "integrate",
          [](const ModelInterface& self, CRef q, CRef v, double dt) {
            VectorXd out(self.nq());
            self.integrate(q, v, dt, out);
            return out;
          },
          py::arg("q"), py::arg("v"), py::arg("dt"), "q ⊕ v·dt (a new array).")
      .def(
          "difference",
          [](const ModelInterface& self, CRef q1, CRef q0) {
            VectorXd out(self.nv());
            self.difference(q1, q0, out);
            return out;
          },
          py::arg("q1"), py::arg("q0"), "v such that integrate(q0, v, 1) = q1.");
  c.def("__repr__", [](const ModelInterface& self) {
    return "<mot.model.ModelInterface '" + self.name() + "' nq=" + std::to_string(self.nq()) +
           " nv=" + std::to_string(self.nv()) + (self.isFloatingBase() ? " floating base>" : ">");
  });

  using model::mujoco::MujocoModel;
  py::class_<MujocoModel, ModelInterface, std::shared_ptr<MujocoModel>>(m, "MujocoModel")
      .def_static(
          "fromUrdf",
          [](const std::string& path, const model::LoadOptions& o) {
            return std::shared_ptr<MujocoModel>(MujocoModel::fromUrdf(path, o));
          },
          py::arg("path"), py::arg("options") = model::LoadOptions{})
      .def_static(
          "fromMjcf",
          [](const std::string& path, const model::LoadOptions& o) {
            return std::shared_ptr<MujocoModel>(MujocoModel::fromMjcf(path, o));
          },
          py::arg("path"), py::arg("options") = model::LoadOptions{})
      .def_static(
          "fromMjcfString",
          [](const std::string& xml, const model::LoadOptions& o) {
            return std::shared_ptr<MujocoModel>(MujocoModel::fromMjcfString(xml, o));
          },
          py::arg("xml"), py::arg("options") = model::LoadOptions{})
      .def("generatedMjcf", &MujocoModel::generatedMjcf)
      .def_static("warningCount", &MujocoModel::warningCount)
      .def_static("lastWarning", &MujocoModel::lastWarning);
}

}  // namespace

void bindModel(py::module_& root) {
  py::module_ m = root.def_submodule("model", "Robot models (mot::model).");
  py::class_<model::LoadOptions>(m, "LoadOptions")
      .def(py::init([](bool floating_base, std::string srdf_path, std::string base) {
             return model::LoadOptions{floating_base, std::move(srdf_path), std::move(base)};
           }),
           py::arg("floating_base") = false, py::arg("srdf_path") = "", py::arg("base") = "")
      .def_readwrite("floating_base", &model::LoadOptions::floating_base)
      .def_readwrite("srdf_path", &model::LoadOptions::srdf_path)
      .def_readwrite("base", &model::LoadOptions::base,
                     "MJCF: the body whose free joint is the floating base (empty: the first free body); other free "
                     "bodies and mocap bodies are world objects, left out of the model.");
  bindSrdf(m);
  bindModelInterface(m);
  // loadModel(path, options) as in C++, or loadModel(path, floating_base=..., srdf_path=...).
  m.def(
      "loadModel",
      [](const std::string& path, std::optional<model::LoadOptions> options, std::optional<bool> floating_base,
         std::optional<std::string> srdf_path, std::optional<std::string> base) {
        model::LoadOptions o = options.value_or(model::LoadOptions{});
        if (floating_base) o.floating_base = *floating_base;
        if (srdf_path) o.srdf_path = *srdf_path;
        if (base) o.base = *base;
        return ModelPtr(model::loadModel(path, o));
      },
      py::arg("path"), py::arg("options") = py::none(), py::kw_only(), py::arg("floating_base") = py::none(),
      py::arg("srdf_path") = py::none(), py::arg("base") = py::none(),
      "Loads a URDF (.urdf) or MJCF (.xml) model with the default backend (MuJoCo).");

  // Coordinates by name (model_interface.h: qOf, vOf): dicts in, dicts out.
  using Named = std::map<std::string, double>;
  auto pairs = [](const Named& values) { return std::vector<std::pair<std::string, double>>(values.begin(), values.end()); };
  m.def(
      "q_of",
      [pairs](const ModelPtr& model, const Named& values, std::optional<Eigen::VectorXd> start) {
        checkNotNull(model.get(), "q_of: model");
        return start ? model::qOf(*model, pairs(values), *start) : model::qOf(*model, pairs(values));
      },
      py::arg("model"), py::arg("values"), py::arg("start") = py::none(),
      "q with the named coordinates set ({'LKneeSag': 1.0}), the others from start (default: neutral).");
  m.def(
      "v_of",
      [pairs](const ModelPtr& model, const Named& values) {
        checkNotNull(model.get(), "v_of: model");
        return model::vOf(*model, pairs(values));
      },
      py::arg("model"), py::arg("values"), "v: zero but the named coordinates.");
  auto named = [](const std::vector<std::string>& names, const Eigen::VectorXd& x, const char* what) {
    if (x.size() != static_cast<Eigen::Index>(names.size()))
      throw std::invalid_argument(std::string(what) + ": expected a vector of size " + std::to_string(names.size()) +
                                  ", got " + std::to_string(x.size()));
    py::dict out;  // insertion order = the coordinates' order
    for (std::size_t i = 0; i < names.size(); ++i) out[py::str(names[i])] = x[static_cast<Eigen::Index>(i)];
    return out;
  };
  m.def(
      "q_dict",
      [named](const ModelPtr& model, const Eigen::VectorXd& q) {
        checkNotNull(model.get(), "q_dict: model");
        return named(model->qNames(), q, "q_dict");
      },
      py::arg("model"), py::arg("q"), "q as {coordinate name: value}, in q's order.");
  m.def(
      "v_dict",
      [named](const ModelPtr& model, const Eigen::VectorXd& v) {
        checkNotNull(model.get(), "v_dict: model");
        return named(model->vNames(), v, "v_dict");
      },
      py::arg("model"), py::arg("v"), "v as {coordinate name: value}, in v's order.");
}

}  // namespace mot::python

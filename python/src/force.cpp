// mot.force: Contacts, the force variables of a contact problem. A Contacts object shares its model's
// ownership, and the force tasks/constraints built on it share the Contacts' (mot/common/shared_ref.h).
#include "common.h"

namespace mot::python {

void bindForce(py::module_& root) {
  py::module_ m = root.def_submodule("force", "Contact force variables (mot::force).");
  using force::Contacts;
  using force::ContactType;
  py::enum_<ContactType>(m, "ContactType")
      .value("Surface", ContactType::Surface, "6 variables per contact: force and torque")
      .value("Point", ContactType::Point, "3 variables per contact: force only");

  py::class_<Contacts, ContactsPtr>(m, "Contacts",
                                    "x = [w_1; ...; w_k], w_i = [f_i; tau_i] (world frame) or f_i for point contacts.")
      .def(py::init([](const ModelPtr& model, std::vector<std::string> links, ContactType type) {
             checkNotNull(model.get(), "Contacts: model");
             return std::make_shared<Contacts>(model, std::move(links), type);
           }),
           py::arg("model"), py::arg("links"), py::arg("type") = ContactType::Surface)
      .def("type", &Contacts::type)
      .def("size", &Contacts::size)
      .def("__len__", &Contacts::size)
      .def("wrenchSize", &Contacts::wrenchSize)
      .def("n", &Contacts::n)
      .def("offset", &Contacts::offset, py::arg("i"))
      .def(
          "linkName",
          [](const Contacts& self, int i) {
            if (i < 0 || i >= self.size()) throw py::index_error("Contacts.linkName: contact index out of range");
            return self.linkName(i);
          },
          py::arg("i"))
      .def(
          "linkId",
          [](const Contacts& self, int i) {
            if (i < 0 || i >= self.size()) throw py::index_error("Contacts.linkId: contact index out of range");
            return self.linkId(i);
          },
          py::arg("i"))
      .def("index", &Contacts::index, py::arg("link"))
      .def(
          "pose",
          [](const Contacts& self, int i) {
            if (i < 0 || i >= self.size()) throw py::index_error("Contacts.pose: contact index out of range");
            Eigen::Isometry3d T;
            self.pose(i, T);
            return toMatrix(T);
          },
          py::arg("i"), "World pose (4 x 4) of contact i's frame, from the model's last update.")
      .def(
          "localWrench",
          [](const Contacts& self, const Eigen::Ref<const Eigen::VectorXd>& x, int i) {
            if (x.size() != self.n())
              throw std::invalid_argument("Contacts.localWrench: x has size " + std::to_string(x.size()) +
                                          ", expected " + std::to_string(self.n()));
            if (i < 0 || i >= self.size()) throw py::index_error("Contacts.localWrench: contact index out of range");
            return self.localWrench(x, i);
          },
          py::arg("x"), py::arg("i"), "Contact i's wrench of x in its own frame.");
}

}  // namespace mot::python

// A reference solution computed entirely in C++, for the Python tests to compare the Python API against
// (private: the leading underscore): examples/two_rocks.cpp's, line by line. (The squat's reference is its
// problem file, examples/squat_paper.yaml, which tests/io/equivalence_test.cpp holds equal to the C++ one.)
#include "common.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/force/contacts.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/force/com.h"

namespace mot::python {
namespace {

// examples/two_rocks.cpp: (CoM) << (FrictionCones + WrenchLimits), iHQP with regularization 1e-12.
Eigen::VectorXd twoRocks(const std::string& models) {
  auto model = model::loadModel(models + "/coman/coman_floating_base.urdf");
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("LAnkLat")] = M_PI / 4;
  q[model->jointIndexQ("RAnkLat")] = -M_PI / 4;
  model->setJointPosition(q);
  model->update();

  using namespace mot::constraints::force;
  auto contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
  auto com = std::make_shared<mot::tasks::force::CoM>(contacts);
  auto cones = std::make_shared<FrictionCones>(contacts, 0.5, ConeLinearization::PerAxis);
  auto limits = std::make_shared<WrenchLimits>(contacts, 300.0);
  mot::stack::AutoStack with_cones(com << (cones + limits));
  with_cones.update();
  mot::solvers::IhqpOptions options;
  options.regularization = 1e-12;
  mot::solvers::Ihqp ihqp(with_cones.problem(), options);
  Eigen::VectorXd x;
  if (ihqp.solve(with_cones.problem(), x) != mot::solvers::Status::Optimal)
    throw std::runtime_error("_reference_two_rocks_solution: iHQP did not return Optimal");
  return x;
}

}  // namespace

void bindReference(py::module_& m) {
  m.def("_reference_two_rocks_solution", &twoRocks, py::arg("models_dir"),
        "examples/two_rocks.cpp's iHQP solution, in C++ (tests).");
}

}  // namespace mot::python

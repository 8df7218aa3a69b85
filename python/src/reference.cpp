// Reference solutions computed entirely in C++, for the Python tests to compare the Python API against
// (private: the leading underscore). They follow examples/squat.cpp and examples/two_rocks.cpp line by line.
#include <algorithm>
#include <cmath>

#include "common.h"
#include "mot/constraints/aggregated.h"
#include "mot/constraints/force/friction_cones.h"
#include "mot/constraints/force/wrench_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/constraints/velocity/velocity_limits.h"
#include "mot/force/contacts.h"
#include "mot/solvers/ihqp.h"
#include "mot/stack/auto_stack.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/force/com.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::python {
namespace {

// examples/squat.cpp: tasks built at the bent posture, the CoM reference of the minimum-jerk ramp at time t,
// then one iHQP solve at the configuration q.
// Returns (status, v): the status is compared too (a cold solve far from the reference may not be Optimal).
py::tuple squat(const std::string& models, const Eigen::Ref<const Eigen::VectorXd>& q_state, double t) {
  constexpr double kDt = 0.001, kRampTime = 4.0, kDepth = 0.2;
  auto model = model::loadModel(models + "/coman/coman_floating_base.urdf");
  Eigen::VectorXd q(model->nq()), v = Eigen::VectorXd::Zero(model->nv());
  model->neutral(q);
  for (const char* knee : {"LKneeSag", "RKneeSag"}) q[model->jointIndexQ(knee)] = 1.0;
  for (const char* hip : {"LHipSag", "RHipSag"}) q[model->jointIndexQ(hip)] = -0.5;
  for (const char* ankle : {"LAnkSag", "RAnkSag"}) q[model->jointIndexQ(ankle)] = -0.5;
  model->setJointPosition(q);
  model->update();

  using namespace mot::tasks::velocity;
  auto lfoot = std::make_shared<Cartesian>(model, "l_sole", "world", "LFoot");
  auto rfoot = std::make_shared<Cartesian>(model, "r_sole", "world", "RFoot");
  auto com = std::make_shared<CoM>(model);
  auto lwrist = std::make_shared<Cartesian>(model, "l_wrist", "Waist", "LWrist");
  auto rwrist = std::make_shared<Cartesian>(model, "r_wrist", "Waist", "RWrist");
  auto posture = std::make_shared<Postural>(model);
  auto joint_limits = std::make_shared<mot::constraints::velocity::JointLimits>(model, kDt);
  auto velocity_limits = std::make_shared<mot::constraints::velocity::VelocityLimits>(model);
  for (auto* task : {lfoot.get(), rfoot.get(), lwrist.get(), rwrist.get()}) task->setLambda(50.0);
  com->setLambda(50.0);
  posture->setLambda(5.0);

  mot::stack::AutoStack stack(((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits);
  stack.update();
  mot::solvers::Ihqp solver(stack.problem());

  const Eigen::Vector3d com0 = com->reference();
  // ramp() of examples/squat.cpp, same expressions (the Python test repeats them bit for bit)
  const double s_lin = std::min(std::max(t / kRampTime, 0.0), 1.0);
  const double rate = t < kRampTime
                          ? (30 * s_lin * s_lin - 60 * s_lin * s_lin * s_lin + 30 * s_lin * s_lin * s_lin * s_lin) / kRampTime
                          : 0.0;
  const double s = 10 * s_lin * s_lin * s_lin - 15 * s_lin * s_lin * s_lin * s_lin + 6 * s_lin * s_lin * s_lin * s_lin * s_lin;
  com->setReference(com0 - Eigen::Vector3d(0, 0, kDepth * s), Eigen::Vector3d(0, 0, -kDepth * rate));
  model->setJointPosition(q_state);
  model->update();
  stack.update();
  const auto status = solver.solve(stack.problem(), v);
  return py::make_tuple(status, v);
}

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
  m.def("_reference_squat_solution", &squat, py::arg("models_dir"), py::arg("q"), py::arg("t") = 0.3,
        "examples/squat.cpp's stack solved once by a new iHQP in C++ at configuration q, CoM reference at time t: "
        "(status, v) (tests).");
  m.def("_reference_two_rocks_solution", &twoRocks, py::arg("models_dir"),
        "examples/two_rocks.cpp's iHQP solution, in C++ (tests).");
}

}  // namespace mot::python

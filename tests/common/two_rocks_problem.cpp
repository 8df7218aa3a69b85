#include "common/two_rocks_problem.h"

#include "common/test_utils.h"

namespace mot::testing {

TwoRocksProblem::TwoRocksProblem(double left_roll, double right_roll) {
  model = mot::model::loadModel(modelPath("coman/coman_floating_base.urdf"));
  Eigen::VectorXd q(model->nq());
  model->neutral(q);
  q[model->jointIndexQ("LAnkLat")] = left_roll;
  q[model->jointIndexQ("RAnkLat")] = right_roll;
  model->setJointPosition(q);
  model->update();
  contacts = std::make_shared<mot::force::Contacts>(model, std::vector<std::string>{"l_sole", "r_sole"});
}

mot::solvers::IhqpOptions TwoRocksProblem::solverOptions() {
  mot::solvers::IhqpOptions options;
  options.regularization = 1e-12;
  return options;
}

}  // namespace mot::testing

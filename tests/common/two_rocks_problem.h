#pragma once
// The founding paper's contact problem, as examples/two_rocks.cpp: COMAN (floating base) with its ankle rolls
// at the given angles (the paper: +45° left, −45° right), the soles as surface contacts. Shared by the force
// and io tests and the benchmarks; each builds its own stack on top.
#include <cmath>
#include <memory>

#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/solvers/ihqp.h"

namespace mot::testing {

struct TwoRocksProblem {
  std::shared_ptr<mot::model::ModelInterface> model;
  std::shared_ptr<mot::force::Contacts> contacts;  ///< l_sole, r_sole

  explicit TwoRocksProblem(double left_roll = M_PI / 4, double right_roll = -M_PI / 4);

  /// Forces are hundreds of newtons: iHQP's default ½λ‖x‖² (λ = 1e-8) would bias Σf by ~1e-6 N; λ = 1e-12
  /// still picks the minimum-norm wrenches among a level's optima.
  static mot::solvers::IhqpOptions solverOptions();
};

}  // namespace mot::testing

#pragma once
// The log columns every closed loop of a problem file writes (mot run, mot sim), between the state and the
// runner's own columns: per task its cost, error and position/reference, per constraint its margin, then
// q_limit_margin and violation (see mot/io/run.h). Private to src/io.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mot/io/problem_file.h"

namespace mot::io::detail {

class ProblemColumns {
 public:
  /// Appends the names to `columns`, remembering where each goes.
  ProblemColumns(LoadedProblem& problem, std::vector<std::string>& columns);
  /// Fills this cycle's values at q (the model's configuration) and v (the applied solution).
  void fill(Eigen::VectorXd& row, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

 private:
  struct TaskColumns {
    tasks::Task* task = nullptr;
    int cost = -1, error = -1, position = -1;  // first of 6 (actual xyz, ref xyz)
  };
  LoadedProblem& p_;
  std::vector<TaskColumns> tasks_;
  int margins_ = 0, q_margin_ = 0;
};

/// Smallest slack of a constraint at x over its finite sides (bounds and general rows).
double margin(const constraints::Constraint& c, const Eigen::VectorXd& x);

}  // namespace mot::io::detail

#pragma once
// The log columns every closed loop of a problem file writes (mot run, mot sim), before the runner's own:
// t, q, v, per task its cost, error and position/reference, per constraint its margin, q_limit_margin,
// violation, solve_us, status, fallback (see mot/io/run.h). And the one solve of a cycle both loops make.
// Private to src/io.
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace mot::io::detail {

/// Wall time since t0, µs.
inline double elapsedUs(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

/// Median of a set of times (0 when empty); reorders them.
inline double median(std::vector<double>& x) {
  if (x.empty()) return 0.0;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
  return x[x.size() / 2];
}

/// One cycle of a closed loop, as mot run and mot sim make it, on the model updated by the caller:
/// AutoStack::step with the file's solver (update, solve, the safe fallback on a failure, the after-solve
/// hooks), then the run's bookkeeping (status counts, failed cycles, smoothness, the levels' attainment,
/// solve time in `solve_times`). No allocation.
struct CycleSolve {
  solvers::Status status;
  double solve_us;
  bool fallback;
};
/// `t`: the cycle's time (for RunResult::levels). `smoothness`: the solution is a velocity, measured by
/// run.smoothness (an inverse-dynamics loop measures the robot's velocity itself).
CycleSolve stepAndRecord(LoadedProblem& p, double t, Eigen::VectorXd& v, RunResult& run, TimeStats& solve_times,
                         bool smoothness = true);

class ProblemColumns {
 public:
  /// Appends the names to `columns`, remembering where each goes.
  ProblemColumns(LoadedProblem& problem, std::vector<std::string>& columns);
  /// Sets the whole row to NaN, then fills this cycle's values: time t, q (the model's configuration), v (the
  /// velocity logged: the applied solution, or the measured one), x (the applied solution: the costs, margins
  /// and violation are at x; for a velocity problem x = v) and the solve's outcome.
  void fill(Eigen::VectorXd& row, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& x,
            const CycleSolve& solve) const;

 private:
  struct TaskColumns {
    tasks::Task* task = nullptr;  // the leaf (its point and signals)
    tasks::Task* node = nullptr;  // what the stack uses (its cost and error): the leaf, or its SubTask
    int cost = -1, error = -1, position = -1;  // position: first of 6 (actual xyz, ref xyz)
    int signals = -1, signal_count = 0;
  };
  struct ConstraintSignals {
    const constraints::Constraint* constraint;  // the leaf
    int first, count;
  };
  LoadedProblem& p_;
  std::vector<TaskColumns> tasks_;
  std::vector<const constraints::Constraint*> constraint_nodes_;
  std::vector<ConstraintSignals> constraint_signals_;
  int margins_ = 0, q_margin_ = 0, solve_ = 0;
};

/// Smallest slack of a constraint at x over its finite sides (bounds and general rows).
double margin(const constraints::Constraint& c, const Eigen::VectorXd& x);

}  // namespace mot::io::detail

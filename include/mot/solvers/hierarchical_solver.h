#pragma once
// The one interface of every hierarchical solver (eHQP, iHQP, any later one): what a stack, a file's run,
// the diagnostics and the Python module need of a solver, so that none of them names a concrete type.
// A solver is built for one problem's shape (init) and then solves it every cycle without allocating.
//
// Choosing one: mot/solvers/make_solver.h (SolverOptions, a typed option: the options struct of the solver
// wanted, e.g. `makeSolver(stack.problem(), IhqpOptions{})`).
//
// Per-level reports (failedLevel, levelSolved, levelMultipliers) have meaning for every solver; a solver that
// has no multipliers (eHQP: no inequalities, so no active rows to price) says so with hasMultipliers().
#include <Eigen/Core>
#include <vector>

#include "mot/solvers/problem.h"

namespace mot::solvers {

class HierarchicalSolver {
 public:
  virtual ~HierarchicalSolver() = default;

  /// "iHQP", "eHQP": the name a problem file's `solver: type:` uses.
  virtual const char* name() const = 0;
  /// Sizes every workspace for this problem's shape (n, its layout, the rows of every level and constraint).
  virtual void init(const Problem& problem) = 0;
  /// One control cycle. x is resized to n only if it has another size. On anything but Optimal, x and
  /// solution() keep the last good solution. InvalidProblem for another shape or layout than init()'s.
  virtual Status solve(const Problem& problem, Eigen::VectorXd& x) = 0;
  /// The last good solution (empty before the first Optimal solve).
  virtual const Eigen::VectorXd& solution() const = 0;

  /// The reduced dimension left after each level in the last solve (n − rank of the levels up to it).
  virtual const std::vector<int>& freedom() const = 0;
  /// The level that failed in the last solve, −1 if none (or if the failure was not a level's: a wrong shape).
  virtual int failedLevel() const = 0;
  /// Whether `level` was solved to its optimum in the last solve (false from a failed level on).
  virtual bool levelSolved(int level) const = 0;
  /// The point the levels above the failed one reached in the last solve (the whole answer when none failed).
  virtual const Eigen::VectorXd& levelStart() const = 0;

  /// Whether levelMultipliers() reports anything (iHQP: yes; eHQP: no, it has no inequalities).
  virtual bool hasMultipliers() const { return false; }
  /// Rows of levelMultipliers(level): the global rows, then the local constraints of levels 0…level.
  virtual int levelMultiplierRows(int /*level*/) const { return 0; }
  /// The multipliers of `level` at the last solve on the problem's rows and its n bounds (see Ihqp); false,
  /// outputs untouched, when there are none (the level was not solved, the sizes are wrong, or
  /// !hasMultipliers()). Allocation-free.
  virtual bool levelMultipliers(int /*level*/, Eigen::Ref<Eigen::VectorXd> /*rows*/,
                                Eigen::Ref<Eigen::VectorXd> /*bounds*/) const {
    return false;
  }

 protected:
  HierarchicalSolver() = default;
  HierarchicalSolver(const HierarchicalSolver&) = default;
  HierarchicalSolver(HierarchicalSolver&&) = default;
  HierarchicalSolver& operator=(const HierarchicalSolver&) = default;
  HierarchicalSolver& operator=(HierarchicalSolver&&) = default;
};

}  // namespace mot::solvers

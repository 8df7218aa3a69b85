#pragma once
// AutoStack: a Stack turned into the solver's mot::solvers::Problem, refilled every cycle without allocation.
//
//     level i:  A_i, b_i, W_i, c_i      ← the level's task
//               lC_i ≤ C_i x ≤ uC_i     ← the level's local constraints: general rows, then each bound as n
//                                         identity rows (ordered as added)
//     global:   lC_g ≤ C_g x ≤ uC_g     ← the general rows of the global constraints
//               lower ≤ x ≤ upper       ← the intersection of the global constraints' bounds (empty if none)
//
// A control cycle is one call, after the user has updated the model:
//
//     model.setJointPosition(q); model.update();
//     const auto cycle = auto_stack.step(solver, v);   // update → solve → afterSolve
//     model.integrate(q, v, dt, q);                    // v: the solution, or the safe fallback
//
// step() is the three calls below, which stay public for those who need to act between them (read the
// problem before the solve, time the solve alone, solve one problem with two solvers); whoever calls them
// calls all three, in this order, once per cycle:
//  - update() fixes the cycle's order: every task and constraint reachable from the stack is updated exactly
//    once (a task shared by two levels, or by a level and a TaskToConstraint, is updated once), children
//    before the composites built from them, tasks before constraints; then the Problem is filled. It is
//    pure: it reads the model and the state committed at the last cycle's end, so two updates equal one.
//  - solver.solve(problem(), v).
//  - afterSolve(status, v) ends the cycle: the safe fallback on a failure, then every state advance (the
//    admittances' filters, the previous solutions, the bound commands) in each node's after-solve hook.
//    A loop without it never advances them (MinimumAcceleration keeps a zero previous solution).
//
// The same AutoStack goes to any hierarchical solver (eHQP, iHQP) built for problem()'s sizes.
#include <memory>
#include <utility>
#include <vector>

#include "mot/solvers/hierarchical_solver.h"
#include "mot/solvers/problem.h"
#include "mot/stack/stack.h"

namespace mot::stack {

class AutoStack {
 public:
  using Ptr = std::shared_ptr<AutoStack>;

  /// Sizes the Problem; throws std::invalid_argument when tasks/constraints disagree on n or the stack is empty.
  explicit AutoStack(Stack stack);
  template <StackOperand S>
    requires(!std::same_as<S, Stack>)
  explicit AutoStack(const S& s) : AutoStack(toStack(s)) {}

  /// What one control cycle did.
  struct Cycle {
    solvers::Status status;  ///< the solver's
    bool fallback;           ///< x is the safe fallback (a failed solve; see afterSolve)
    double solve_us;         ///< wall time of the solve alone, microseconds
  };
  /// One control cycle on the model's current state (update it first): update(), solver.solve(problem(), x),
  /// afterSolve(status, x). x is what to apply. No allocation once x has size n.
  Cycle step(solvers::HierarchicalSolver& solver, Eigen::VectorXd& x);

  /// Updates every task and constraint once, then refills problem(). Pure (see above). No allocation.
  void update();

  const solvers::Problem& problem() const { return problem_; }
  const Stack& stack() const { return stack_; }
  int n() const { return problem_.n; }
  /// x's layout, the blocks its tasks name (mot/stack/layout.h): [v (nv)] for velocity IK; empty when none names any.
  const Blocks& blocks() const { return problem_.blocks; }
  int levels() const { return static_cast<int>(problem_.levels.size()); }

  /// Every task and constraint, in update order (each once).
  const std::vector<tasks::Task*>& tasksInUpdateOrder() const { return tasks_; }
  const std::vector<constraints::Constraint*>& constraintsInUpdateOrder() const { return constraints_; }

  /// Call once per cycle after the solve, with its status and x: size n, or empty when a first solve failed
  /// before any solution existed (x is then sized n); any other size throws std::invalid_argument.
  ///  - a failed solve (status ≠ Optimal) replaces x by the SAFE FALLBACK: per coordinate, the point nearest
  ///    to zero of this cycle's bounds, intersected over every bound constraint of the stack (local, global
  ///    and the ones AccelerationLimits/JerkLimits yield to). With AccelerationLimits built within
  ///    JointLimits and VelocityLimits, that is braking toward zero by at most a_max·dt, never toward or past
  ///    a position limit beyond what the limit bounds allow; without bounds it is a stop (x = 0). General
  ///    rows (e.g. ConvexHull) are not re-checked by the fallback. The contact-wrench blocks ("wrench:<link>",
  ///    of an inverse-dynamics or a force problem's x) are the exception: they keep the last Optimal
  ///    solution's wrenches (zero before any), so that the torques still carry the robot's weight on its
  ///    contacts (zero wrenches make them a free-floating robot's gravity compensation).
  ///  - then every task's and constraint's after-solve hook gets x (MinimumAcceleration's and
  ///    AccelerationLimits' previous solution, ...), so no caller feeds them by hand.
  /// Returns true when the fallback was applied. No allocation once x has size n.
  bool afterSolve(solvers::Status status, Eigen::VectorXd& x);
  /// The safe fallback alone (see afterSolve), written into x (size n).
  void safeFallback(Eigen::Ref<Eigen::VectorXd> x) const;

  /// Cost of level i's task at x (½ ‖A x − b‖²_W + cᵀx, with the last update's data).
  double computeCost(int level, const Eigen::Ref<const Eigen::VectorXd>& x) const;
  /// Largest violation at x of every constraint (local and global) and bound, last update's data.
  double constraintViolation(const Eigen::Ref<const Eigen::VectorXd>& x) const;

 private:
  void fill();

  Stack stack_;
  solvers::Problem problem_;
  std::vector<tasks::Task*> tasks_;
  std::vector<constraints::Constraint*> constraints_;
  std::vector<constraints::Constraint*> global_bounds_;  // global constraints that have bounds
  std::vector<tasks::Task*> hook_tasks_;                  // the tasks on x (not under a Placed node)
  std::vector<constraints::Constraint*> hook_constraints_;  // the constraints on x
  std::vector<constraints::Constraint*> all_bounds_;     // every reachable constraint with bounds, update order
  std::vector<std::pair<int, int>> wrench_columns_;     // (offset, size) of each "wrench:" block of x
  Eigen::VectorXd last_good_;                           // the last Optimal x (kept when x has wrench blocks)
};

}  // namespace mot::stack

#pragma once
// AutoStack: a Stack turned into the solver's mot::solvers::Problem, refilled every cycle without allocation.
//
//     level i:  A_i, b_i, W_i, c_i      ← the level's task
//               lC_i ≤ C_i x ≤ uC_i     ← the level's local constraints: general rows, then each bound as n
//                                         identity rows (ordered as added)
//     global:   lC_g ≤ C_g x ≤ uC_g     ← the general rows of the global constraints
//               lower ≤ x ≤ upper       ← the intersection of the global constraints' bounds (empty if none)
//
// update() is the one place where the cycle's order is fixed: every task and constraint reachable from the
// stack is updated exactly once (a task shared by two levels, or by a level and a TaskToConstraint, is
// updated once), children before the composites built from them, tasks before constraints; then the
// Problem is filled. The user updates the model before calling it:
//
//     model.setJointPosition(q); model.update();
//     auto_stack.update();
//     const auto status = solver.solve(auto_stack.problem(), v);
//     auto_stack.afterSolve(status, v);      // safe fallback on failure; feeds v to tasks with memory
//     model.integrate(q, v, dt, q);
//
// The same AutoStack goes to any hierarchical solver (eHQP, iHQP) built for problem()'s sizes.
#include <memory>
#include <utility>
#include <vector>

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

  /// Updates every task and constraint once, then refills problem(). No allocation.
  void update();

  const solvers::Problem& problem() const { return problem_; }
  const Stack& stack() const { return stack_; }
  int n() const { return problem_.n; }
  /// x's layout, the blocks its tasks name (mot/stack/layout.h); empty when none names any (velocity IK).
  const Blocks& blocks() const { return problem_.blocks; }
  int levels() const { return static_cast<int>(problem_.levels.size()); }

  /// Every task and constraint, in update order (each once).
  const std::vector<tasks::Task*>& tasksInUpdateOrder() const { return tasks_; }
  const std::vector<constraints::Constraint*>& constraintsInUpdateOrder() const { return constraints_; }

  /// Call once per cycle after the solve, with its status and x (resized to n if needed, i.e. when a first
  /// solve failed before any solution existed):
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

#pragma once
// Which levels of a stack a closed loop failed to attain, when, and which rows held them back: the
// diagnostics of mot/stack/diagnostics.h gathered cycle by cycle, for a run's summary (mot run, mot sim):
//   level 2 (CoM) unattained from t = 2.8 s to the end (201 of 3001 cycles); saturated: JointLimits[LKneeSag].upper
//   (201 cycles), VelocityLimits[LHipSag].lower (12 cycles)
// A level is attained at a cycle as diagnose() says: ‖A x − b‖ ≤ 1e-6·max(1, ‖b‖) at the applied x. While it
// is not, every row and bound of its QP with a nonzero multiplier at that cycle is counted (iHQP only: the
// level's QP is where the rows act; with eHQP attainment alone is recorded).
//
// Cost: add() is allocation-free and costs a product A x per level plus a pass over each level's
// multipliers (bench/diagnostics_bench.cpp measures it beside a cycle's solve); the names are made once, by
// summary().
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mot/solvers/hierarchical_solver.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/diagnostics.h"

namespace mot::stack {

class LevelWatch {
 public:
  /// Per level: its cycles unattained and, per slot of its QP, the unattained cycles at which that slot
  /// pushed from its lower and from its upper side. A slot is what a row constrains (Constraint::rowSubject:
  /// the row itself, or a collision pair wherever its row is that cycle), then each bound.
  struct Level {
    std::int64_t unattained = 0;
    std::int64_t unsolved = 0;      ///< of those, cycles at which the level's QP was not solved (a failed cycle)
    std::int64_t failed = 0;        ///< cycles at which this level's QP failed (iHQP's failedLevel())
    solvers::Status first_failure = solvers::Status::Optimal;  ///< the status of the first of them
    double first_failure_t = -1;
    double first = -1, last = -1;   ///< t of the first and of the last unattained cycle (−1: none)
    double since = -1;              ///< start of the current unattained stretch (−1: attained now)
    std::vector<std::int64_t> lower, upper;
  };

  LevelWatch() = default;
  /// Sized for `stack` as built (its levels, rows and n) and, when given, the solver built for stack.problem()
  /// (its rows are counted when it has multipliers: iHQP). The watch keeps no reference: add() and summary() are given them again.
  LevelWatch(const AutoStack& stack, const solvers::HierarchicalSolver* solver);

  /// After the cycle at time t whose solve returned `status` applied x (the solve's answer, or the fallback),
  /// with the stack and solver the watch was sized for (solver null, or without multipliers: attainment only). Allocation-free.
  void add(const AutoStack& stack, const solvers::HierarchicalSolver* solver, solvers::Status status, double t,
           const Eigen::Ref<const Eigen::VectorXd>& x);

  std::int64_t cycles() const { return cycles_; }
  double lastTime() const { return last_t_; }
  const std::vector<Level>& levels() const { return levels_; }

  /// One line per level that was unattained at some cycle (empty when every level was attained throughout),
  /// and one per level whose QP failed at some cycle ("level 1 (CoM) failed at 48 of 4001 cycles, the first (t = 1.03 s) Infeasible");
  /// at most `rows` saturated rows each, most frequent first. `labels` (one per level) and `variable_names`
  /// (one per variable) as in diagnose().
  std::string summary(const AutoStack& stack, const std::vector<std::string>& labels = {},
                      const std::vector<std::string>& variable_names = {}, int rows = 6) const;

 private:
  // One constraint of a level's QP, where its rows sit among levelMultipliers' rows and its slots among the
  // counters: general rows [row, row + rows) count into [slot, slot + its rowSubjects()), bounds (bound_row ≥ 0)
  // into [bound_slot, bound_slot + n).
  struct Occurrence {
    int level, index;  // level −1: stack.globalConstraints()[index]; else stack.levels()[level].constraints[index]
    int row, rows, slot, bound_row, bound_slot;
  };
  static const constraints::Constraint& constraintOf(const AutoStack& stack, const Occurrence& o);
  RowNames slotNames(const AutoStack& stack, int level, const std::vector<std::string>& variable_names) const;

  std::vector<Level> levels_;
  std::vector<std::vector<Occurrence>> occurrences_;  // per level
  std::vector<int> global_bound_slot_;                // per level: the first of the n global bounds' slots
  // Per level and slot: the cycle a side was last counted at (a link pair with several shape pairs pushing
  // at one cycle counts that cycle once).
  std::vector<std::vector<std::int64_t>> counted_lower_, counted_upper_;
  bool rows_ = false;  // sized with a solver: the rows are counted
  Eigen::VectorXd residual_, y_, z_;
  std::int64_t cycles_ = 0;
  double last_t_ = 0;
};

}  // namespace mot::stack

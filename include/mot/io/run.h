#pragma once
// What the `mot` command does with a loaded problem file (mot/io/problem_file.h): one solve, and a closed-loop
// kinematic run.
//
// solveOnce: references at t = 0, update, one solve; per level the cost ½‖A x − b‖²_W (+ cᵀx) and the residual
// ‖A x − b‖ of the level's task, and the largest constraint violation.
//
// runClosedLoop (velocity problems), for k = 0 … cycles−1, t = k·dt:
//     p.setTime(t); model.setJointPosition(q); p.update(); status = solve(v);
//     p.autoStack().afterSolve(status, v)   (the safe fallback on a failed cycle; the previous solution
//                                           of MinimumAcceleration, AccelerationLimits, ...)
//     log the row; q ← integrate(q, v, dt)
// With admittance tasks, each cycle first gives them ideal sensors' readings of run.external_wrenches (the
// wrenches on a CartesianAdmittance's sensor link, in its frame; τ = h − Σ Jᵀ w for a JointAdmittance).
// (the loop of examples/squat.cpp). v is what was applied: the solution, or the fallback. Columns of the
// log, in this order:
//     t                      s
//     q_<joint>              nq coordinates (a free joint: q_<joint>_0 … _6 = x y z qw qx qy qz)
//     v_<joint>              the solution, nv coordinates (a free joint: v_<joint>_0 … _5)
//     <task>_cost            ½‖A v − b‖²_W (+ cᵀv) of each task of the file as the stack uses it (its own
//                            weight, its `indices`), this cycle
//     <task>_error           ‖e‖ of the task's error, for CoM, Cartesian, Postural and Gaze tasks (over the
//                            file's `indices` when it gives them: the rows the stack uses)
//     <task>_x/_y/_z, <task>_ref_x/_y/_z     position and reference (CoM: world; Cartesian: base frame)
//     <task>_wrench_fx … _tz CartesianAdmittance: the filtered wrench it yields to (task axes, its point)
//     <task>_displacement    JointAdmittance: ‖δ‖, how far its reference has yielded (rad)
//     <constraint>_margin    smallest slack of the constraint at v (min over its finite sides of
//                            upper − value and value − lower; < 0: violated; inf: nothing bounded)
//     <constraint>_distance  SelfCollision, CollisionAvoidance: their pairs' smallest distance at q (m; < 0:
//                            penetrating; inf: every pair beyond d_i)
//     q_limit_margin         smallest distance of a joint to its position limit at q (rad or m; < 0: outside)
//     violation              AutoStack::constraintViolation(v)
//     solve_us               wall time of the solve, µs
//     fallback               1 when the cycle failed and the safe fallback was applied, else 0
//     status                 solvers::Status as a number: 0 Optimal, 1 Infeasible, 2 IterationLimit,
//                            3 NumericalFailure, 4 InvalidProblem, 5 Unbounded
// jointTable: one row per joint coordinate (q index, q_min, q_max, v_max) — the limits the plots draw.
// wrenchTable (force problems): one row per contact, world and local (contact frame) wrench.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "mot/io/log_writer.h"
#include "mot/io/problem_file.h"
#include "mot/io/smoothness.h"

namespace mot::io {

struct LevelReport {
  std::string label;  ///< e.g. "LFoot + RFoot"
  int rows = 0;
  double cost = 0, residual = 0;
};

struct SolveReport {
  solvers::Status status = solvers::Status::Optimal;
  Eigen::VectorXd x;
  double solve_us = 0;
  double violation = 0;
  std::vector<LevelReport> levels;
  /// Per level, by name: the rows that block it and, for an Infeasible level, the conflict (iHQP; empty for
  /// eHQP). See LoadedProblem::diagnose.
  std::vector<stack::LevelDiagnosis> diagnosis;
};

SolveReport solveOnce(LoadedProblem& problem);

struct RunResult {
  Log log;
  int cycles = 0;
  std::vector<int> status_counts = std::vector<int>(5, 0);  ///< per solvers::Status value
  double median_us = 0, max_us = 0, total_us = 0;
  Eigen::VectorXd q_final;
  int fallbacks = 0;           ///< failed cycles, each given the safe fallback
  SmoothnessMeter smoothness;  ///< on the applied joint velocities (mot/io/smoothness.h)
};

/// The largest in-memory log a run may make (GiB); checkLogSize() refuses a longer run by name.
inline constexpr double kMaxLogGiB = 4.0;
void checkLogSize(const LoadedProblem& problem, int cycles, int columns);

/// `progress(k, cycles)` is called after every cycle (may be empty). Velocity problems only (throws otherwise).
RunResult runClosedLoop(LoadedProblem& problem, const std::function<void(int, int)>& progress = {});

/// The joint-limit table (columns: q_index, q_min, q_max, v_max) and the name of each row ("q_<joint>").
Log jointTable(const model::ModelInterface& model, std::vector<std::string>& names);
/// Names of the q coordinates ("q_<joint>" or "q_<joint>_<k>") and of the v coordinates.
std::vector<std::string> coordinateNames(const model::ModelInterface& model, bool velocity);

/// Force problems: one row per contact — contact index, the world wrench [fx fy fz tx ty tz] and the same in the
/// contact's frame (_local); a point contact's torques are 0. The CSV also names the link (second column).
Log wrenchTable(const force::Contacts& contacts, const Eigen::VectorXd& x);
void writeWrenchCsv(const force::Contacts& contacts, const Eigen::VectorXd& x, const std::string& path);

/// A one-screen text summary of a run.
std::string summarize(const LoadedProblem& problem, const RunResult& result);

}  // namespace mot::io

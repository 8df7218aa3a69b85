#pragma once
// What the `mot` command does with a loaded problem file (mot/io/problem_file.h): one solve, and a closed-loop
// kinematic run.
//
// solveOnce: references at t = 0, update, one solve; per level the cost ½‖A x − b‖²_W (+ cᵀx) and the residual
// ‖A x − b‖ of the level's task, and the largest constraint violation.
//
// runClosedLoop (velocity problems), for k = 0 … cycles−1, t = k·dt:
//     p.setTime(t); model.setJointPosition(q); p.step(v)   (update, solve, the safe fallback on a failed
//                                           cycle, the previous solution of MinimumAcceleration, ...)
//     log the row; q ← integrate(q, v, dt)
// Inverse dynamics (`variables: inverse_dynamics`) on the ideal robot: the model also gets v, the solution x
// is [q̈ ; wrenches] held over the period: q ← integrate(q, v + ½ q̈ dt, dt) (the step JointLimits predicts) and
// v ← v + q̈ dt, logged (the costs, margins and violation are at x).
// With admittance tasks, each cycle first gives them ideal sensors' readings of run.external_wrenches (the
// wrenches on a CartesianAdmittance's sensor link, in its frame; τ = h − Σ Jᵀ w for a JointAdmittance).
// (the loop of examples/squat_paper.cpp). v is what was applied: the solution, or the fallback. Columns of the
// log, in this order:
//     t                      s
//     q_<coordinate>         nq coordinates, named as model.qNames() (the floating base: q_base_x … q_base_qz)
//     v_<coordinate>         the solution, nv coordinates, as model.vNames() (v_base_x … v_base_wz)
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
// The log streams to disk as the loop runs and memory stays bounded whatever the duration (RunOptions below):
// a run is refused only for a cycle count its counter cannot hold (problem_file.h: 2e9), never for its log.
// jointTable: one row per joint coordinate (q index, q_min, q_max, v_max) — the limits the plots draw.
// wrenchTable (force problems): one row per contact, world and local (contact frame) wrench.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "mot/io/log_writer.h"
#include "mot/io/problem_file.h"
#include "mot/io/smoothness.h"
#include "mot/stack/level_watch.h"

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

/// Solve (or cycle) times of a run: total, max and median. The median is exact (every time kept) for runs of
/// up to kExactTimes cycles; a longer run's is read from a histogram of log-spaced bins (a ratio of 1.001 from
/// 1e-3 µs to 1e8 µs: within 0.05 %), so that memory does not grow with the run. add() does not allocate.
class TimeStats {
 public:
  static constexpr std::int64_t kExactTimes = 1 << 20;
  static constexpr std::size_t kBins = 25340;  ///< ln(1e11) / ln(1.001)
  /// `expected`: the number of times the run will add (chooses exact or histogram, and reserves).
  explicit TimeStats(std::int64_t expected = 0);
  void add(double us);
  std::int64_t count() const { return count_; }
  double total() const { return total_; }
  double max() const { return max_; }
  double mean() const { return count_ ? total_ / static_cast<double>(count_) : 0.0; }
  /// The element of rank count/2 (upper median), 0 when empty; reorders the kept times.
  double median();

 private:
  void bin(double us);
  std::vector<double> times_;
  std::vector<std::int64_t> bins_;  // the histogram, when the run is longer than kExactTimes
  std::int64_t count_ = 0;
  double total_ = 0, max_ = 0;
};

/// What summarize() reports of a run's rows, gathered row by row as they are logged (so that the log itself
/// need not be kept): the last row, per task the largest error, the closest approach of a joint to a position
/// limit (first row and joint reaching it), per collision constraint its closest distance and the cycles
/// penetrating, the largest violation, the time of the first failed cycle. add() does not allocate.
class RunStatistics {
 public:
  RunStatistics() = default;
  RunStatistics(const LoadedProblem& problem, const std::vector<std::string>& columns);
  void add(const Eigen::Ref<const Eigen::VectorXd>& row);

  std::int64_t rows = 0;
  Eigen::VectorXd last;       ///< the last row logged
  std::vector<int> task_cost, task_error;  ///< per task (p.taskNames()): its columns (error −1: none)
  std::vector<double> error_max;           ///< per task: max of its error over the rows (from 0; NaN rows skipped)
  double joint_closest = std::numeric_limits<double>::infinity(), joint_closest_t = 0;
  int joint_closest_q = -1;   ///< q index of the joint, −1 when no joint has a finite limit
  bool joint_closest_upper = false;
  std::vector<std::string> dampers;        ///< the collision constraints' names
  std::vector<int> damper_col;
  std::vector<double> damper_closest, damper_closest_t;
  std::vector<std::int64_t> damper_penetrating;
  double worst_violation = 0;           ///< over the cycles whose solve was Optimal
  double worst_fallback_violation = 0;  ///< over the failed cycles (the safe fallback checks bounds only)
  double first_failure_t = std::numeric_limits<double>::quiet_NaN();

 private:
  int first_q_ = 0, nq_ = 0, violation_ = -1, fallback_ = -1;
  Eigen::VectorXd q_min_, q_max_;
};

/// How a closed loop keeps its log (runClosedLoop, runSimulation).
///
/// The log streams to `csv` (CsvStream: one row per cycle as the loop makes it, flushed at least every second
/// and on every exit, a failing run included: the rows so far stay). In memory the run keeps the whole log
/// (RunResult::log, complete) only when the planned one fits memory_log_bytes (cycles × columns × 8 bytes);
/// otherwise RunResult::log is a DecimatedLog of at most kReplayFrames + 1 rows (for the replay: cycle 0 and
/// every s-th cycle, s starting at the replay's 50 frames per second, s doubling whenever the copy is full, and
/// the last row), RunResult::log_complete is false, and the rows are on disk only. The summary
/// (RunStatistics), the smoothness and the times (TimeStats) are computed in the loop either way. In all, a
/// run's log holds at most max(memory_log_bytes, (kReplayFrames + 1) rows) plus 2 MiB of write buffers and up
/// to 8 MiB per time series, whatever the duration. A run too long for its log in memory is therefore never
/// refused; only a cycle count the loop's counter cannot hold is (problem_file.h).
/// `mat` non-empty: the .mat is written at the end of a run that did not throw — from the in-memory log when it
/// is complete (Log::writeMat), otherwise from a raw sidecar (`mat` + ".part", streamed with the CSV and
/// removed after) by writeMatFromRaw. A log too large for one level-5 variable (matVariableBytes above
/// kMatMaxVariableBytes) is no reason to refuse the run: RunResult::mat_error says so (MatTooLarge's
/// message: the CSV is complete) and no sidecar is streamed.
struct RunOptions {
  std::string csv;
  std::string mat;
  std::size_t memory_log_bytes = kMemoryLogBytes;
  std::function<void(int, int)> progress;  ///< called after every cycle with (done, cycles); may be empty
  /// When given and true after a cycle, the run ends there (RunResult::interrupted) and finishes as a run
  /// that ended: the log is complete up to that cycle, the .mat written. `mot` sets it on SIGINT or SIGTERM.
  const std::atomic<bool>* stop = nullptr;

  static constexpr std::size_t kMemoryLogBytes = 64u << 20;  ///< 64 MiB: 5 minutes of a 25-column log at 1 kHz
  static constexpr int kReplayFrames = 10000;
};

struct RunResult {
  Log log;                     ///< every row when log_complete, else the decimated rows (RunOptions)
  bool log_complete = true;
  std::string csv_path;        ///< where the log streamed ("" when RunOptions::csv was empty)
  std::int64_t rows = 0;       ///< rows logged (= cycles unless a simulation stopped early)
  int cycles = 0;
  std::vector<int> status_counts = std::vector<int>(solvers::kStatusCount, 0);  ///< per solvers::Status value
  double median_us = 0, max_us = 0, total_us = 0;
  Eigen::VectorXd q_final;
  int fallbacks = 0;           ///< failed cycles, each given the safe fallback
  SmoothnessMeter smoothness;  ///< on the applied joint velocities (mot/io/smoothness.h)
  RunStatistics statistics;    ///< what the summary reports, gathered in the loop
  stack::LevelWatch levels;    ///< per level: when unattained, and the rows that held it (summary: "level 2 (CoM) ...")
  /// The first failed cycle's diagnosis (iHQP): its failed level, and for an Infeasible one the conflicting rows
  /// (mot/stack/diagnostics.h; made once per run, at that cycle). Empty when no cycle failed.
  std::string first_failure;
  std::string mat_error;       ///< RunOptions::mat could not be written (MatTooLarge's or the I/O error's message), else empty
  bool interrupted = false;    ///< RunOptions::stop ended the run after `rows` cycles
};

/// `progress(k, cycles)` is called after every cycle (may be empty). Velocity problems only (throws otherwise).
/// The whole log in memory, no file (a run with more than RunOptions::kMemoryLogBytes of log keeps the
/// decimated rows only: use the overload with a CSV).
RunResult runClosedLoop(LoadedProblem& problem, const std::function<void(int, int)>& progress = {});
RunResult runClosedLoop(LoadedProblem& problem, const RunOptions& options);

/// The joint-limit table (columns: q_index, q_min, q_max, v_max) and the name of each row ("q_<joint>").
Log jointTable(const model::ModelInterface& model, std::vector<std::string>& names);
/// Names of the q coordinates ("q_" + model.qNames()) and of the v coordinates ("v_" + model.vNames()).
std::vector<std::string> coordinateNames(const model::ModelInterface& model, bool velocity);

/// Force problems: one row per contact — contact index, the world wrench [fx fy fz tx ty tz] and the same in the
/// contact's frame (_local); a point contact's torques are 0. The CSV also names the link (second column).
Log wrenchTable(const force::Contacts& contacts, const Eigen::VectorXd& x);
void writeWrenchCsv(const force::Contacts& contacts, const Eigen::VectorXd& x, const std::string& path);

/// A SelfCollision pair left out when the problem was built (closer than d_s at the start; see
/// mot/constraints/velocity/self_collision.h): mot solve's JSON and every summary list them.
struct DroppedCollisionPair {
  std::string constraint, links;
  double distance = 0.0;  ///< m, at the start
};
std::vector<DroppedCollisionPair> droppedCollisionPairs(const LoadedProblem& problem);

/// A one-screen text summary of a run.
std::string summarize(const LoadedProblem& problem, const RunResult& result);

}  // namespace mot::io

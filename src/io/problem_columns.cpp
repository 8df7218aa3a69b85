#include "problem_columns.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "mot/common/math.h"
#include "mot/stack/diagnostics.h"

namespace mot::io::detail {

CycleSolve stepAndRecord(LoadedProblem& p, double t, Eigen::VectorXd& v, RunResult& run, TimeStats& solve_times,
                         bool smoothness) {
  // One cycle: a failed one applies the safe fallback (never the stale last solution), and the tasks and
  // constraints with memory advance with what was applied.
  const auto cycle = p.autoStack().step(p.solver(), v);
  CycleSolve c{cycle.status, cycle.solve_us, cycle.fallback};
  solve_times.add(c.solve_us);
  ++run.status_counts[static_cast<std::size_t>(c.status)];
  // The first failure of the run is diagnosed once (it allocates; later cycles only count, RunResult::levels),
  // at the solver's last good solution (v is the fallback now).
  if (c.fallback && run.fallbacks == 0 && run.first_failure.empty()) {
    for (const auto& level : p.diagnose(c.status, p.solver().solution()))
      if (level.level == p.solver().failedLevel()) run.first_failure = stack::describe({level});
    if (!run.first_failure.empty() && run.first_failure.back() == '\n') run.first_failure.pop_back();
  }
  run.fallbacks += c.fallback ? 1 : 0;
  if (smoothness) run.smoothness.add(v);
  run.levels.add(p.autoStack(), &p.solver(), c.status, t, v);
  return c;
}

double margin(const constraints::Constraint& c, const Eigen::VectorXd& x) {
  double m = kInf;
  if (c.hasBounds())
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      if (std::isfinite(c.upperBound()[i])) m = std::min(m, c.upperBound()[i] - x[i]);
      if (std::isfinite(c.lowerBound()[i])) m = std::min(m, x[i] - c.lowerBound()[i]);
    }
  if (c.rows() > 0) {
    const Eigen::VectorXd y = c.A() * x;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
      if (std::isfinite(c.upperA()[i])) m = std::min(m, c.upperA()[i] - y[i]);
      if (std::isfinite(c.lowerA()[i])) m = std::min(m, y[i] - c.lowerA()[i]);
    }
  }
  return m;
}

ProblemColumns::ProblemColumns(LoadedProblem& p, std::vector<std::string>& columns) : p_(p) {
  columns.push_back("t");
  for (const auto& n : coordinateNames(p.model(), false)) columns.push_back(n);
  for (const auto& n : coordinateNames(p.model(), true)) columns.push_back(n);
  for (const std::string& name : p.taskNames()) {
    TaskColumns tc;
    tc.task = p.task(name).get();
    tc.node = p.taskNode(name).get();
    tc.cost = static_cast<int>(columns.size());
    columns.push_back(name + "_cost");
    // The error over the rows the stack uses (the node's: a SubTask's are the file's `indices`).
    if (tc.node->trackingError().size() > 0) {
      tc.error = static_cast<int>(columns.size());
      columns.push_back(name + "_error");
    }
    if (tc.task->trackedPoint()) {
      tc.position = static_cast<int>(columns.size());
      for (const char* axis : {"_x", "_y", "_z"}) columns.push_back(name + axis);
      for (const char* axis : {"_ref_x", "_ref_y", "_ref_z"}) columns.push_back(name + axis);
    }
    // What else it reports: an admittance's wrench, or how far it has yielded.
    const auto signals = tc.task->signalNames();
    tc.signals = static_cast<int>(columns.size());
    tc.signal_count = static_cast<int>(signals.size());
    for (const auto& s : signals) columns.push_back(name + "_" + s);
    tasks_.push_back(tc);
  }
  margins_ = static_cast<int>(columns.size());
  for (const auto& name : p.constraintNames()) {
    columns.push_back(name + "_margin");
    constraint_nodes_.push_back(p.constraintNode(name).get());  // on the stack's x (placed, `indices`)
  }
  // What the constraints report: a collision constraint's smallest distance (m; < 0 penetrating) at this
  // cycle's q, a TorqueLimits' largest |τ_i(v)| / τ_max,i at the applied v.
  for (const auto& name : p.constraintNames()) {
    const auto* c = p.constraint(name).get();
    const auto signals = c->signalNames();
    if (signals.empty()) continue;
    constraint_signals_.push_back({c, static_cast<int>(columns.size()), static_cast<int>(signals.size())});
    for (const auto& s : signals) columns.push_back(name + "_" + s);
  }
  q_margin_ = static_cast<int>(columns.size());
  columns.push_back("q_limit_margin");
  columns.push_back("violation");
  solve_ = static_cast<int>(columns.size());
  for (const char* c : {"solve_us", "status", "fallback"}) columns.push_back(c);
}

void ProblemColumns::fill(Eigen::VectorXd& row, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& x, const CycleSolve& solve) const {
  row.setConstant(std::numeric_limits<double>::quiet_NaN());
  row[0] = t;
  row.segment(1, q.size()) = q;
  row.segment(1 + q.size(), v.size()) = v;
  row[solve_] = solve.solve_us;
  row[solve_ + 1] = static_cast<double>(static_cast<int>(solve.status));
  row[solve_ + 2] = solve.fallback ? 1.0 : 0.0;
  for (const auto& tc : tasks_) {
    row[tc.cost] = tc.node->computeCost(x);
    if (tc.error >= 0) row[tc.error] = tc.node->trackingError().norm();
    if (tc.position >= 0) {
      const auto point = tc.task->trackedPoint();
      row.segment<3>(tc.position) = point->actual;
      row.segment<3>(tc.position + 3) = point->reference;
    }
    if (tc.signal_count > 0) tc.task->signals(row.segment(tc.signals, tc.signal_count));
  }
  for (std::size_t i = 0; i < p_.constraintNames().size(); ++i)
    row[margins_ + static_cast<int>(i)] = margin(*constraint_nodes_[i], x);
  for (const auto& s : constraint_signals_) s.constraint->signals(x, row.segment(s.first, s.count));
  const auto& model = p_.model();
  double q_margin = kInf;
  for (int i = model.isFloatingBase() ? 7 : 0; i < model.nq(); ++i) {
    if (std::isfinite(model.qMax()[i])) q_margin = std::min(q_margin, model.qMax()[i] - q[i]);
    if (std::isfinite(model.qMin()[i])) q_margin = std::min(q_margin, q[i] - model.qMin()[i]);
  }
  row[q_margin_] = q_margin;
  row[q_margin_ + 1] = p_.autoStack().constraintViolation(x);
}

}  // namespace mot::io::detail

#include "problem_columns.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "mot/common/math.h"
#include "mot/stack/diagnostics.h"
#include "mot/stack/placed.h"
#include "mot/tasks/acceleration/cartesian.h"
#include "mot/tasks/acceleration/com.h"
#include "mot/tasks/acceleration/postural.h"
#include "mot/tasks/sub_task.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/cartesian_admittance.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/joint_admittance.h"
#include "mot/tasks/velocity/postural.h"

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
    // The rows the stack uses: a SubTask's (the file's `indices`), also under its placement (inverse dynamics).
    const tasks::Task* selection = tc.node;
    if (const auto* placed = dynamic_cast<const stack::PlacedTask*>(selection)) selection = &placed->inner();
    if (const auto* sub = dynamic_cast<const tasks::SubTask*>(selection)) tc.rows = sub->selectedRows();
    tc.cost = static_cast<int>(columns.size());
    columns.push_back(name + "_cost");
    const bool has_error = dynamic_cast<tasks::acceleration::Com*>(tc.task) ||
                           dynamic_cast<tasks::acceleration::Cartesian*>(tc.task) ||
                           dynamic_cast<tasks::acceleration::Postural*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Com*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Cartesian*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Postural*>(tc.task) ||
                           dynamic_cast<tasks::velocity::Gaze*>(tc.task);
    if (has_error) {
      tc.error = static_cast<int>(columns.size());
      columns.push_back(name + "_error");
    }
    if (dynamic_cast<tasks::velocity::Com*>(tc.task) || dynamic_cast<tasks::velocity::Cartesian*>(tc.task) ||
        dynamic_cast<tasks::acceleration::Com*>(tc.task) || dynamic_cast<tasks::acceleration::Cartesian*>(tc.task)) {
      tc.position = static_cast<int>(columns.size());
      for (const char* axis : {"_x", "_y", "_z"}) columns.push_back(name + axis);
      for (const char* axis : {"_ref_x", "_ref_y", "_ref_z"}) columns.push_back(name + axis);
    }
    // The admittances: the wrench a CartesianAdmittance yields to, how far a JointAdmittance has moved.
    if (dynamic_cast<tasks::velocity::CartesianAdmittance*>(tc.task)) {
      tc.admittance = static_cast<int>(columns.size());
      for (const char* a : {"_wrench_fx", "_wrench_fy", "_wrench_fz", "_wrench_tx", "_wrench_ty", "_wrench_tz"})
        columns.push_back(name + a);
    } else if (dynamic_cast<tasks::velocity::JointAdmittance*>(tc.task)) {
      tc.admittance = static_cast<int>(columns.size());
      columns.push_back(name + "_displacement");
    }
    tasks_.push_back(tc);
  }
  margins_ = static_cast<int>(columns.size());
  for (const auto& name : p.constraintNames()) {
    columns.push_back(name + "_margin");
    constraint_nodes_.push_back(p.constraintNode(name).get());  // on the stack's x (placed, `indices`)
  }
  // Collision constraints: the smallest distance of their pairs (m; < 0 penetrating), at this cycle's q.
  for (const auto& name : p.constraintNames())
    if (auto* damper = dynamic_cast<constraints::velocity::CollisionDamper*>(p.constraint(name).get())) {
      dampers_.emplace_back(damper, static_cast<int>(columns.size()));
      columns.push_back(name + "_distance");
    }
  // TorqueLimits: the largest |τ_i(v)| / τ_max,i of the estimate at the applied v.
  for (const auto& name : p.constraintNames())
    if (auto* torque = dynamic_cast<constraints::velocity::TorqueLimits*>(p.constraint(name).get())) {
      torques_.emplace_back(torque, static_cast<int>(columns.size()));
      columns.push_back(name + "_load");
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
    // ‖e‖ over the rows the stack uses (all, or the file's `indices`).
    auto norm = [&tc](const auto& e) {
      if (tc.rows.empty()) return e.norm();
      double s = 0;
      for (int i : tc.rows) s += e[i] * e[i];
      return std::sqrt(s);
    };
    if (auto* acom = dynamic_cast<tasks::acceleration::Com*>(tc.task)) {
      row[tc.error] = norm(acom->error());
      row.segment<3>(tc.position) = acom->reference() - acom->error();  // e = c_ref − c
      row.segment<3>(tc.position + 3) = acom->reference();
    } else if (auto* acart = dynamic_cast<tasks::acceleration::Cartesian*>(tc.task)) {
      row[tc.error] = norm(acart->error());
      row.segment<3>(tc.position) = acart->pose().translation();
      row.segment<3>(tc.position + 3) = acart->reference().translation();
    } else if (auto* apost = dynamic_cast<tasks::acceleration::Postural*>(tc.task)) {
      row[tc.error] = norm(apost->error());
    } else if (auto* com = dynamic_cast<tasks::velocity::Com*>(tc.task)) {
      row[tc.error] = norm(com->error());
      row.segment<3>(tc.position) = com->actualPosition();
      row.segment<3>(tc.position + 3) = com->reference();
    } else if (auto* cart = dynamic_cast<tasks::velocity::Cartesian*>(tc.task)) {
      row[tc.error] = norm(cart->error());
      row.segment<3>(tc.position) = cart->actualPose().translation();
      row.segment<3>(tc.position + 3) = cart->commandedReference().translation();
      if (auto* ca = dynamic_cast<tasks::velocity::CartesianAdmittance*>(tc.task)) row.segment<6>(tc.admittance) = ca->taskWrench();
    } else if (auto* post = dynamic_cast<tasks::velocity::Postural*>(tc.task)) {
      row[tc.error] = norm(post->error());
      if (auto* ja = dynamic_cast<tasks::velocity::JointAdmittance*>(tc.task)) row[tc.admittance] = ja->displacement().norm();
    } else if (auto* gaze = dynamic_cast<tasks::velocity::Gaze*>(tc.task)) {
      row[tc.error] = norm(gaze->error());
    }
  }
  for (std::size_t i = 0; i < p_.constraintNames().size(); ++i)
    row[margins_ + static_cast<int>(i)] = margin(*constraint_nodes_[i], x);
  for (const auto& [damper, column] : dampers_) row[column] = damper->minimumDistance();
  for (const auto& [torque, column] : torques_) row[column] = torque->load(x);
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

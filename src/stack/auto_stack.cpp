#include "mot/stack/auto_stack.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"
#include "node_walk.h"

namespace mot::stack {
namespace {
int localRows(const Level& level) {
  int rows = 0;
  for (const auto& c : level.constraints) rows += c->rows() + (c->hasBounds() ? c->n() : 0);
  return rows;
}

// Writes constraint c's rows (general, then bounds as identity rows) from `row` on; returns the next row.
int writeRows(const constraints::Constraint& c, solvers::LinearConstraints& out, int row) {
  const int r = c.rows();
  out.C.middleRows(row, r) = c.A();
  out.lower.segment(row, r) = c.lowerA();
  out.upper.segment(row, r) = c.upperA();
  row += r;
  if (c.hasBounds()) {
    out.lower.segment(row, c.n()) = c.lowerBound();
    out.upper.segment(row, c.n()) = c.upperBound();
    row += c.n();
  }
  return row;
}

}  // namespace

AutoStack::AutoStack(Stack stack) : stack_(std::move(stack)) {
  if (stack_.levels().empty()) throw std::invalid_argument("AutoStack: the stack has no level");
  const int n = stack_.levels().front().task->n();
  detail::NodeWalk collector;
  for (const Level& level : stack_.levels()) {
    collector.visit(level.task);
    for (const auto& c : level.constraints) collector.visit(c);
  }
  for (const auto& c : stack_.globalConstraints()) collector.visit(c);
  // x's layout: the blocks every task and constraint that names them agrees on (one that names none spans
  // all of x). A task on a part of x (an acceleration task on qddot) must be placed first.
  const Blocks* blocks = nullptr;
  std::string first_name;  // the task or constraint that set `blocks`
  auto checkBlocks = [&](const Blocks& b, const std::string& what, const std::string& name) {
    if (b.empty()) return;
    if (!blocks) {
      blocks = &b;
      first_name = what + " '" + name + "'";
    }
    if (sameBlocks(b, *blocks)) return;
    // A velocity node (x = v) beside another family's: no layout joins them, x means two things.
    const auto velocity = [](const Blocks& x) { return x.size() == 1 && x[0].name == kVelocityBlock; };
    if (velocity(b) != velocity(*blocks))
      throw std::invalid_argument("AutoStack: " + what + " '" + name + "' is on " + describeBlocks(b) + ", " +
                                  first_name + " on " + describeBlocks(*blocks) +
                                  ": a velocity task or constraint (x = v) cannot share a stack with another "
                                  "family's (use the same family's type, e.g. acceleration::Cartesian)");
    throw std::invalid_argument("AutoStack: " + what + " '" + name + "' acts on " + describeBlocks(b) + ", " +
                                first_name + " on " + describeBlocks(*blocks) +
                                ": place both in one layout (mot/stack/layout.h, Layout::place)");
  };
  const std::string hint = " (a task on a part of x is placed in the problem's layout first: Layout::place)";
  for (std::size_t k = 0; k < collector.tasks.size(); ++k) {
    const auto* t = collector.tasks[k];
    if (!collector.task_on_x[k]) continue;
    if (t->n() != n)
      throw std::invalid_argument("AutoStack: task '" + t->name() + "' has " + std::to_string(t->n()) +
                                  " variables, the first level has " + std::to_string(n) + hint);
    checkBlocks(t->blocks(), "task", t->name());
  }
  for (std::size_t k = 0; k < collector.constraints.size(); ++k) {
    const auto* c = collector.constraints[k];
    if (!collector.constraint_on_x[k]) continue;
    if (c->n() != n)
      throw std::invalid_argument("AutoStack: constraint '" + c->name() + "' has " + std::to_string(c->n()) +
                                  " variables, the first level has " + std::to_string(n) + hint);
    checkBlocks(c->blocks(), "constraint", c->name());
  }
  if (blocks) problem_.blocks = *blocks;
  // Inverse dynamics: q̈ and contact wrenches are tied by the equations of motion, or the wrenches are free
  // and the solution is not a motion the robot can make. A fixed base's torques absorb anything, so
  // there a TorqueLimits on the fixed-base model (or nothing) is enough.
  bool qddot = false, wrenches = false;
  for (const Block& b : problem_.blocks) {
    qddot = qddot || b.name == kAccelerationBlock;
    wrenches = wrenches || b.name.rfind("wrench:", 0) == 0;
  }
  if (qddot && wrenches) {
    bool tied = false;
    for (const auto* t : collector.tasks) tied = tied || t->tiesDynamics();
    for (const auto* c : collector.constraints) tied = tied || c->tiesDynamics();
    if (!tied)
      throw std::invalid_argument(
          "AutoStack: x " + describeBlocks(problem_.blocks) +
          " is an inverse-dynamics problem without its dynamics: add acceleration::DynamicFeasibility as a "
          "constraint (stack << layout(constraints::TaskToConstraint(dynamics))), or the wrenches are free");
  }
  // The wrench blocks' columns, whose safe fallback is the last good solution's wrenches (see afterSolve).
  {
    int offset = 0;
    for (const Block& b : problem_.blocks) {
      if (b.name.rfind("wrench:", 0) == 0) wrench_columns_.push_back({offset, b.size});
      offset += b.size;
    }
    last_good_ = Eigen::VectorXd::Zero(n);
  }
  hook_tasks_ = collector.tasksOnX();
  hook_constraints_ = collector.constraintsOnX();
  for (auto* c : hook_constraints_)
    if (c->hasBounds()) all_bounds_.push_back(c);
  tasks_ = std::move(collector.tasks);
  constraints_ = std::move(collector.constraints);

  problem_.n = n;
  problem_.levels.resize(stack_.levels().size());
  for (std::size_t i = 0; i < stack_.levels().size(); ++i) {
    const Level& level = stack_.levels()[i];
    solvers::Level& out = problem_.levels[i];
    out.resize(level.task->rows(), n, localRows(level));
    if (level.task->hasLinearTerm()) out.c.setZero(n);
    int row = 0;
    for (const auto& c : level.constraints) {
      row += c->rows();
      if (c->hasBounds()) {
        out.constraints.C.middleRows(row, n).setIdentity();  // constant: written once
        row += n;
      }
    }
  }
  int global_rows = 0;
  for (const auto& c : stack_.globalConstraints()) {
    global_rows += c->rows();
    if (c->hasBounds()) global_bounds_.push_back(c.get());
  }
  problem_.global.resize(global_rows, n);
  if (!global_bounds_.empty()) {
    problem_.lower_bound.setConstant(n, -kInf);
    problem_.upper_bound.setConstant(n, kInf);
  }
  update();
}

AutoStack::Cycle AutoStack::step(solvers::HierarchicalSolver& solver, Eigen::VectorXd& x) {
  update();
  const auto t0 = std::chrono::steady_clock::now();
  const solvers::Status status = solver.solve(problem_, x);
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return {status, afterSolve(status, x), us};
}

void AutoStack::update() {
  for (tasks::Task* t : tasks_) t->updateNode();
  for (constraints::Constraint* c : constraints_) c->updateNode();
  fill();
}

void AutoStack::fill() {
  for (std::size_t i = 0; i < problem_.levels.size(); ++i) {
    const Level& level = stack_.levels()[i];
    solvers::Level& out = problem_.levels[i];
    const tasks::Task& t = *level.task;
    out.A = t.A();
    out.b = t.b();
    out.W = t.W();
    if (out.c.size() > 0) out.c = t.c();
    int row = 0;
    for (const auto& c : level.constraints) row = writeRows(*c, out.constraints, row);
  }
  int row = 0;
  for (const auto& c : stack_.globalConstraints()) {
    const int r = c->rows();
    problem_.global.C.middleRows(row, r) = c->A();
    problem_.global.lower.segment(row, r) = c->lowerA();
    problem_.global.upper.segment(row, r) = c->upperA();
    row += r;
  }
  if (!global_bounds_.empty()) {
    problem_.lower_bound.setConstant(-kInf);
    problem_.upper_bound.setConstant(kInf);
    for (const auto* c : global_bounds_) {
      problem_.lower_bound = problem_.lower_bound.cwiseMax(c->lowerBound());
      problem_.upper_bound = problem_.upper_bound.cwiseMin(c->upperBound());
    }
  }
}

void AutoStack::safeFallback(Eigen::Ref<Eigen::VectorXd> x) const {
  if (x.size() != n()) throw std::invalid_argument("AutoStack::safeFallback: x must have size n = " + std::to_string(n()));
  for (int i = 0; i < n(); ++i) {
    double lo = -kInf, hi = kInf;
    for (const auto* c : all_bounds_) {
      lo = std::max(lo, c->lowerBound()[i]);
      hi = std::min(hi, c->upperBound()[i]);
    }
    if (!(lo <= hi) && !all_bounds_.empty()) {
      // Contradictory bounds: the last one in update order (a constraint that yields to the others, when
      // there is one) decides.
      lo = all_bounds_.back()->lowerBound()[i];
      hi = all_bounds_.back()->upperBound()[i];
    }
    x[i] = lo <= hi ? std::clamp(0.0, lo, hi) : 0.0;
  }
}

bool AutoStack::afterSolve(solvers::Status status, Eigen::VectorXd& x) {
  if (x.size() != n() && x.size() != 0)
    throw std::invalid_argument("AutoStack::afterSolve: x has size " + std::to_string(x.size()) + ", the problem n = " +
                                std::to_string(n()) + " (empty is accepted: a first solve that failed)");
  const bool failed = status != solvers::Status::Optimal || x.size() != n() || !x.allFinite();
  if (x.size() != n()) x.setZero(n());
  if (failed) {
    safeFallback(x);
    // Contact wrenches: the load the contacts carried at the last good solution, not zero. Zero wrenches
    // turn the torques into a free-floating robot's gravity compensation, and a standing robot's legs give
    // way under its weight; the last distribution holds it (q̈ is the bounds' nearest-zero as elsewhere).
    for (const auto& [offset, size] : wrench_columns_) x.segment(offset, size) = last_good_.segment(offset, size);
  } else if (!wrench_columns_.empty()) {
    last_good_ = x;
  }
  for (tasks::Task* t : hook_tasks_) t->afterSolve(x);  // a Placed node passes its columns on
  for (constraints::Constraint* c : hook_constraints_) c->afterSolve(x);
  return failed;
}

double AutoStack::computeCost(int level, const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (level < 0 || level >= levels()) throw std::invalid_argument("AutoStack::computeCost: no such level");
  return stack_.levels()[static_cast<std::size_t>(level)].task->computeCost(x);
}

double AutoStack::constraintViolation(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  double v = 0.0;
  for (const Level& level : stack_.levels())
    for (const auto& c : level.constraints) v = std::max(v, c->violation(x));
  for (const auto& c : stack_.globalConstraints()) v = std::max(v, c->violation(x));
  return v;
}

}  // namespace mot::stack

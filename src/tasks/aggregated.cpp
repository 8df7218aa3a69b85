#include "mot/tasks/aggregated.h"

#include <sstream>

#include <stdexcept>

namespace mot::tasks {
namespace {

int totalRows(const std::vector<Task::Ptr>& tasks) {
  int rows = 0;
  for (const auto& t : tasks) {
    if (!t) throw std::invalid_argument("Aggregated: null task");
    rows += t->rows();
  }
  return rows;
}

int commonSize(const std::vector<Task::Ptr>& tasks) {
  if (tasks.empty()) throw std::invalid_argument("Aggregated: needs at least one task");
  for (const auto& t : tasks)
    if (!t) throw std::invalid_argument("Aggregated: null task");
  const int n = tasks.front()->n();
  for (const auto& t : tasks)
    if (t->n() != n)
      throw std::invalid_argument("Aggregated: task '" + t->name() + "' has " + std::to_string(t->n()) +
                                  " variables, task '" + tasks.front()->name() + "' has " + std::to_string(n));
  for (const auto& t : tasks)
    if (!sameBlocks(t->blocks(), tasks.front()->blocks()))
      throw std::invalid_argument("Aggregated: task '" + t->name() + "' acts on " + describeBlocks(t->blocks()) +
                                  ", task '" + tasks.front()->name() + "' on " +
                                  describeBlocks(tasks.front()->blocks()) +
                                  " (place both in one layout first: mot/stack/layout.h)");
  return n;
}

bool anyLinear(const std::vector<Task::Ptr>& tasks) {
  for (const auto& t : tasks)
    if (t->hasLinearTerm()) return true;
  return false;
}

std::string joinNames(const std::vector<Task::Ptr>& tasks) {
  std::string name;
  for (const auto& t : tasks) name += (name.empty() ? "" : "+") + (t ? t->name() : std::string("null"));
  return name;
}

}  // namespace

Aggregated::Aggregated(std::vector<Task::Ptr> tasks, std::string name)
    : Task(name.empty() ? joinNames(tasks) : name, totalRows(tasks), commonSize(tasks),
           anyLinear(tasks)),
      tasks_(std::move(tasks)) {
  composite_ = true;
  inner_weight_.setZero(rows(), rows());
  if (!tasks_.front()->blocks().empty()) setBlocks(tasks_.front()->blocks());
}

bool Aggregated::isFlattenable() const {
  if (!isActive() || lambda() != 1.0 || !userWeight().isIdentity(0.0)) return false;
  for (bool m : activeJointsMask())
    if (!m) return false;
  return true;
}

std::string Aggregated::rowLabel(int row) const {
  for (const auto& t : tasks_) {
    if (row < t->rows()) return t->name() + "." + t->rowLabel(row);
    row -= t->rows();
  }
  return Task::rowLabel(row);
}

std::string Aggregated::expression(const std::function<std::string(const Task&)>& label) const {
  if (tasks_.size() == 1) {
    std::ostringstream w;
    w << userWeight()(0, 0);
    return w.str() + " * " + label(*tasks_[0]);
  }
  std::string out;
  for (std::size_t i = 0; i < tasks_.size(); ++i) out += (i ? " + " : "") + label(*tasks_[i]);
  return out;
}

void Aggregated::computeAB() {
  int row = 0;
  if (c_.size() > 0) c_.setZero();
  for (const auto& t : tasks_) {
    const int r = t->rows();
    A_.middleRows(row, r) = t->A();
    b_.segment(row, r) = t->b();
    inner_weight_.block(row, row, r, r) = t->W();
    if (t->hasLinearTerm()) c_ += t->c();
    row += r;
  }
  if (c_.size() > 0) c_ *= linearScale();
  composeWeight(inner_weight_);
}

Aggregated::Ptr aggregate(std::vector<Task::Ptr> operands) {
  std::vector<Task::Ptr> tasks;
  tasks.reserve(operands.size());
  for (auto& t : operands) {
    auto* agg = dynamic_cast<Aggregated*>(t.get());
    // use_count 1: the operand was a temporary nobody else holds, so splicing its children is invisible.
    if (agg && t.use_count() == 1 && agg->isFlattenable()) {
      tasks.insert(tasks.end(), agg->children().begin(), agg->children().end());
    } else {
      tasks.push_back(std::move(t));
    }
  }
  return std::make_shared<Aggregated>(std::move(tasks));
}

Aggregated::Ptr aggregate(Task::Ptr a, Task::Ptr b) {
  std::vector<Task::Ptr> operands;
  operands.push_back(std::move(a));
  operands.push_back(std::move(b));
  return aggregate(std::move(operands));
}

Aggregated::Ptr scale(double w, const Task::Ptr& task) {
  auto agg = std::make_shared<Aggregated>(std::vector<Task::Ptr>{task}, std::to_string(w) + "*" + task->name());
  agg->setWeight(w);
  return agg;
}

}  // namespace mot::tasks

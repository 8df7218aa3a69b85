#include "mot/tasks/sub_task.h"

#include <algorithm>

#include <stdexcept>

namespace mot::tasks {
namespace {

const Task::Ptr& checked(const Task::Ptr& task) {
  if (!task) throw std::invalid_argument("SubTask: null task");
  return task;
}

std::string rowsName(const Task::Ptr& task, const std::vector<int>& rows) {
  std::string name = checked(task)->name() + "%{";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) name += ',';
    name += std::to_string(rows[i]);
  }
  return name + "}";
}

}  // namespace

SubTask::SubTask(Task::Ptr task, std::vector<int> rows, std::string name)
    : Task(name.empty() ? rowsName(task, rows) : name, static_cast<int>(rows.size()), checked(task)->n(),
           task->hasLinearTerm()),
      child_{std::move(task)},
      rows_(std::move(rows)) {
  composite_ = true;
  std::vector<bool> seen(static_cast<std::size_t>(child_[0]->rows()), false);
  for (int r : rows_) {
    if (r < 0 || r >= child_[0]->rows())
      throw std::invalid_argument("SubTask of '" + child_[0]->name() + "': row " + std::to_string(r) +
                                  " out of range [0, " + std::to_string(child_[0]->rows()) + ")");
    if (seen[static_cast<std::size_t>(r)])
      throw std::invalid_argument("SubTask of '" + child_[0]->name() + "': row " + std::to_string(r) + " repeated");
    seen[static_cast<std::size_t>(r)] = true;
  }
  inner_weight_.setZero(this->rows(), this->rows());
  if (!child_[0]->blocks().empty()) setBlocks(child_[0]->blocks());
  keeps_point_ = std::any_of(rows_.begin(), rows_.end(), [](int r) { return r < 3; });
  error_.setZero(child_[0]->trackingError().size() > 0 ? this->rows() : 0);
}

Eigen::Ref<const Eigen::VectorXd> SubTask::trackingError() const {
  const auto e = child_[0]->trackingError();
  if (error_.size() == 0 || e.size() == 0) return Eigen::Map<const Eigen::VectorXd>(nullptr, 0);
  for (Eigen::Index i = 0; i < error_.size(); ++i) error_[i] = e[rows_[static_cast<std::size_t>(i)]];
  return error_;
}

std::optional<TrackedPoint> SubTask::trackedPoint() const {
  return keeps_point_ ? child_[0]->trackedPoint() : std::nullopt;
}

void SubTask::setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                                const Eigen::Vector3d& acceleration) {
  if (!keeps_point_) Task::setPointReference(p, velocity, acceleration);  // throws
  child_[0]->setPointReference(p, velocity, acceleration);
}

std::string SubTask::expression(const std::function<std::string(const Task&)>& label) const {
  std::string rows;
  for (std::size_t i = 0; i < rows_.size(); ++i) rows += (i ? ", " : "") + std::to_string(rows_[i]);
  return label(*child_[0]) + " % [" + rows + "]";
}

std::string SubTask::rowLabel(int row) const {
  if (row < 0 || row >= static_cast<int>(rows_.size())) return Task::rowLabel(row);
  return child_[0]->rowLabel(rows_[static_cast<std::size_t>(row)]);
}

void SubTask::computeAB() {
  const Task& t = *child_[0];
  const int r = rows();
  for (int i = 0; i < r; ++i) {
    const int ri = rows_[static_cast<std::size_t>(i)];
    A_.row(i) = t.A().row(ri);
    b_[i] = t.b()[ri];
    for (int j = 0; j < r; ++j) inner_weight_(i, j) = t.W()(ri, rows_[static_cast<std::size_t>(j)]);
  }
  if (c_.size() > 0) c_ = linearScale() * t.c();
  composeWeight(inner_weight_);
}

}  // namespace mot::tasks

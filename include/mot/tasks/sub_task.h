#pragma once
// SubTask: a selection of rows of a task (OpenSoT's SubTask, the `%` operator):
//
//     A = A_T[rows, :],  b = b_T[rows],  W = S · W_T[rows, rows] · S,  c = s · c_T
//
// with S = W_user^½ of the SubTask's own weight (identity by default), s its scalar weight.
// Example: only the position rows of a Cartesian task, `cartesian % Rows{0, 1, 2}`.
#include <vector>

#include "mot/tasks/task.h"

namespace mot {
/// Row indices for the `%` operator: `task % Rows{0, 1, 2}`.
using Rows = std::vector<int>;
}  // namespace mot

namespace mot::tasks {

class SubTask : public Task {
 public:
  using Ptr = std::shared_ptr<SubTask>;

  /// `rows`: distinct indices in [0, task->rows()) (checked; throws std::invalid_argument), in output order.
  SubTask(Task::Ptr task, std::vector<int> rows, std::string name = "");

  const std::vector<Task::Ptr>& children() const override { return child_; }
  const std::vector<int>& selectedRows() const { return rows_; }
  /// The selected row's label in the task it is taken from.
  std::string rowLabel(int row) const override;

  // Introspection (Task): its rows of the task's error; the task's point while it keeps one of the point's
  // rows (0–2), which then also takes the point's reference; "task % [rows]".
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override;
  std::optional<TrackedPoint> trackedPoint() const override;
  void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                         const Eigen::Vector3d& acceleration) override;
  std::string expression(const std::function<std::string(const Task&)>& label) const override;

 protected:
  void computeAB() override;

 private:
  std::vector<Task::Ptr> child_;  // exactly one
  std::vector<int> rows_;
  Eigen::MatrixXd inner_weight_;
  bool keeps_point_ = false;                 // some row in 0–2
  mutable Eigen::VectorXd error_;            // trackingError()'s rows, sized once
};

template <TaskPointer T>
SubTask::Ptr operator%(const T& task, const std::vector<int>& rows) {
  return std::make_shared<SubTask>(Task::Ptr(task), rows);
}

}  // namespace mot::tasks

#pragma once
// CoM: position of the centre of mass in the world frame.
//
//     A = J_com                  3 x nv (world frame)
//     b = ċ_ref + λ (c_ref − c)  m/s;  c, c_ref in m (world), ċ_ref the feed-forward CoM velocity, λ in 1/s
//
// The reference starts at the current CoM: update the model before constructing the task.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class CoM : public Task {
 public:
  using Ptr = std::shared_ptr<CoM>;

  explicit CoM(model::ModelRef model, std::string name = "com");
  /// "x", "y", "z" (world axes).
  std::string rowLabel(int row) const override { return row >= 0 && row < 3 ? std::string(1, "xyz"[row]) : Task::rowLabel(row); }

  /// A still target (world, m): the feed-forward velocity becomes 0.
  void setReference(const Eigen::Vector3d& position);
  /// ... moving at `velocity` (m/s, feed-forward).
  void setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);
  const Eigen::Vector3d& reference() const { return reference_; }
  const Eigen::Vector3d& referenceVelocity() const { return velocity_ref_; }
  /// Reference = current CoM, feed-forward = 0.
  void resetReference();
  /// CoM at the last update and error c_ref − c.
  const Eigen::Vector3d& actualPosition() const { return com_; }
  const Eigen::Vector3d& error() const { return error_; }

  // Introspection (Task): the error, the CoM and its reference; trajectories move the reference.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }
  std::optional<TrackedPoint> trackedPoint() const override { return TrackedPoint{com_, reference_, -1, -1}; }
  void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity, const Eigen::Vector3d&) override {
    setReference(p, velocity);
  }

 protected:
  void computeAB() override;

 private:
  const model::ModelInterface& model_;
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero(), velocity_ref_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero(), error_ = Eigen::Vector3d::Zero();
};

}  // namespace mot::tasks::velocity

#pragma once
// acceleration::CoM: the centre of mass, at acceleration level (world frame).
//
//     A = J_com                                                 3 x nv
//     b = c̈_ref + K_d (ċ_ref − J_com v) + K_p (c_ref − c) − J̇_com v     m/s²
//
// Gains: acceleration_task.h (default K_p = 100/s²). The reference starts at the current CoM, still.
#include "mot/tasks/acceleration/acceleration_task.h"

namespace mot::tasks::acceleration {

class CoM : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<CoM>;

  explicit CoM(model::ModelRef model, std::string name = "com");
  /// "x", "y", "z" (world axes).
  std::string rowLabel(int row) const override { return row >= 0 && row < 3 ? std::string(1, "xyz"[row]) : Task::rowLabel(row); }

  void setReference(const Eigen::Vector3d& position);
  void setReference(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                    const Eigen::Vector3d& acceleration);
  const Eigen::Vector3d& reference() const { return reference_; }
  /// c_ref − c at the last update.
  const Eigen::Vector3d& error() const { return error_; }

  // Introspection (Task): the error, the CoM and its reference; trajectories move the reference.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }
  std::optional<TrackedPoint> trackedPoint() const override { return TrackedPoint{com_, reference_, -1, -1}; }
  void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                         const Eigen::Vector3d& acceleration) override {
    setReference(p, velocity, acceleration);
  }

 protected:
  void computeAB() override;

 private:
  Eigen::Vector3d reference_, velocity_ref_, acc_ref_, com_, com_velocity_, jdot_v_, error_;
};

}  // namespace mot::tasks::acceleration

#pragma once
// acceleration::Cartesian: the pose of a link, at acceleration level, in the world frame.
//
//     A = J                                                   6 x nv, rows [linear ; angular], world-aligned
//     b = ẍ_ref + K_d (ẋ_ref − J v) + K_p e − J̇ v              [m/s² ; rad/s²]
//     e = [ p_ref − p ; log(R_ref Rᵀ) ]                         as mot/tasks/velocity/cartesian.h
//
// p, R: the link origin's position and orientation (world); J̇v: ModelInterface::getJdotTimesV (the
// classical acceleration at q̈ = 0). ẋ_ref, ẍ_ref: feed-forward twist and its rate (world). Gains:
// acceleration_task.h (default K_p = 100/s²). The reference starts at the current pose, still.
// Relative to a base link (the velocity task's option) is not offered yet: the relative J̇v is not in the
// model interface.
#include <string_view>

#include "mot/tasks/acceleration/acceleration_task.h"

namespace mot::tasks::acceleration {

class Cartesian : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<Cartesian>;

  /// Unknown links throw with the closest names.
  Cartesian(std::string name, const model::ModelInterface& model, std::string_view link);

  void setReference(const Eigen::Isometry3d& world_T_ref);
  void setReference(const Eigen::Isometry3d& world_T_ref, const model::Vector6d& twist,
                    const model::Vector6d& acceleration);
  const Eigen::Isometry3d& reference() const { return reference_; }
  /// e at the last update.
  const model::Vector6d& error() const { return error_; }
  int link() const { return link_; }

 protected:
  void computeAB() override;

 private:
  int link_;
  Eigen::Isometry3d reference_, pose_;
  model::Vector6d twist_ref_, acc_ref_, error_, twist_, jdot_v_;
};

}  // namespace mot::tasks::acceleration

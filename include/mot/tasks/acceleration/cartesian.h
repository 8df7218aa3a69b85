#pragma once
// acceleration::Cartesian: the pose of a link, at acceleration level, relative to a base frame (the world, or
// any link, as mot/tasks/velocity/cartesian.h).
//
//     A = J                                                   6 x nv, rows [linear ; angular], base frame
//     b = ẍ_ref + K_d (ẋ_ref − J v) + K_p e − J̇ v              [m/s² ; rad/s²]
//     e = [ p_ref − p ; log(R_ref Rᵀ) ]                         as mot/tasks/velocity/cartesian.h
//
// p, R: the link origin's position and orientation in the base frame. ẋ_ref, ẍ_ref: feed-forward twist and
// its rate (base frame). Gains: acceleration_task.h (default K_p = 100/s²). The reference starts at the
// current pose, still.
//  - World (the default): J the link's Jacobian, J̇v ModelInterface::getJdotTimesV (the classical
//    acceleration at q̈ = 0).
//  - A base link b (distal d): J = ModelInterface::getRelativeJacobian, whose rows are the base-frame
//    ṗ = R_bᵀ(ṙ − ω_b × r) and ω = R_bᵀ(ω_d − ω_b), r = p_d − p_b (world). Differentiating them at q̈ = 0,
//    with a_d, a_b, α_d, α_b the links' J̇v (world):
//        J̇v = R_bᵀ [ a_d − a_b − α_b × r − 2 ω_b × ṙ + ω_b × (ω_b × r) ;  α_d − α_b − ω_b × (ω_d − ω_b) ]
//    (tests/tasks/acceleration_tasks_test.cpp checks it by finite differences). Moving the base link does
//    not change these rows: a hand relative to the pelvis.
#include <string_view>

#include "mot/tasks/acceleration/acceleration_task.h"

namespace mot::tasks::acceleration {

class Cartesian : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<Cartesian>;

  /// Unknown links throw with the closest names. `base_link` = "world" for the world frame (whether or not
  /// the model has a link of that name).
  Cartesian(std::string name, const model::ModelInterface& model, std::string_view link,
            std::string_view base_link = "world");
  /// "x", "y", "z", "rx", "ry", "rz" (the base frame's axes; the link's in body-frame mode).
  std::string rowLabel(int row) const override {
    static const char* const kAxes[6] = {"x", "y", "z", "rx", "ry", "rz"};
    return row >= 0 && row < 6 ? kAxes[row] : Task::rowLabel(row);
  }

  /// The reference pose in the base frame, still.
  void setReference(const Eigen::Isometry3d& base_T_ref);
  /// ... with its twist and the twist's rate (base frame; m/s, rad/s and m/s², rad/s²).
  void setReference(const Eigen::Isometry3d& base_T_ref, const model::Vector6d& twist,
                    const model::Vector6d& acceleration);
  const Eigen::Isometry3d& reference() const { return reference_; }
  /// e at the last update.
  const model::Vector6d& error() const { return error_; }
  /// The link's pose in the base frame at the last update.
  const Eigen::Isometry3d& pose() const { return pose_; }
  int link() const { return link_; }
  /// −1 for the world.
  int baseLink() const { return base_; }

  // Introspection (Task): the error, the link and its reference in the base frame; trajectories move the
  // reference's position.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }
  std::optional<TrackedPoint> trackedPoint() const override {
    return TrackedPoint{pose_.translation(), reference_.translation(), base_, link_};
  }
  void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                         const Eigen::Vector3d& acceleration) override;

 protected:
  void computeAB() override;

 private:
  // The base-frame pose, twist (= J v) and J̇v at the current state (the world's, or relative to base_).
  void relativeState();

  int link_, base_ = -1;
  Eigen::Isometry3d reference_, pose_, base_pose_;
  model::Vector6d twist_ref_, acc_ref_, error_, twist_, jdot_v_, base_twist_, base_jdot_v_;
};

}  // namespace mot::tasks::acceleration

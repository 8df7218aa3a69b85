#pragma once
// acceleration::Cartesian: the pose of a point of a link, at acceleration level, relative to a base frame
// (the world, or any link), with the options of mot/tasks/velocity/cartesian.h (base link, offset, body frame).
//
//     A = J                                                   6 x nv, rows [linear ; angular], base frame
//     b = ẍ_ref + K_d (ẋ_ref − J v) + K_p e − J̇ v              [m/s² ; rad/s²]
//     e = [ p_ref − p ; log(R_ref Rᵀ) ]                         as mot/tasks/velocity/cartesian.h
//
// p, R, J and J̇v are mot/tasks/frame_feature.h's (the point `offset` of the link, in the base frame; with a
// base link, the relative rows, which moving the base link does not change: a hand relative to the pelvis).
// ẋ_ref, ẍ_ref: feed-forward twist and its rate (base frame). Gains: acceleration_task.h (default
// K_p = 100/s²). The reference starts at the current pose, still.
//  - Body-frame option: the same equation's rows in the link's axes, A = blkdiag(Rᵀ, Rᵀ) J and
//        b = ẍ_ref + K_d (ẋ_ref − blkdiag(Rᵀ, Rᵀ) J v) + blkdiag(Rᵀ, Rᵀ) (K_p e − J̇ v)
//    with ẋ_ref, ẍ_ref given in the link's axes. All six rows ask what the base-frame ones ask; `%` then picks
//    link axes (e.g. only the tool's z). (The rows are the link-axis components of the base-frame
//    acceleration, not the derivative of the body twist, as velocity::Cartesian's are its components.)
#include <string_view>

#include "mot/tasks/acceleration/acceleration_task.h"
#include "mot/tasks/frame_feature.h"

namespace mot::tasks::acceleration {

class Cartesian : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<Cartesian>;

  /// Unknown links throw with the closest names. `base_link` = "world" for the world frame (whether or not
  /// the model has a link of that name).
  /// `name`: empty for the link's name.
  Cartesian(model::ModelRef model, std::string_view link, std::string_view base_link = "world",
            std::string name = "");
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
  /// Reference = current pose, still (reads the model as last updated).
  void resetReference();

  /// Point on the link (link frame, m) whose position is controlled. Default: the link origin. The
  /// reference does not move: resetReference() puts it on the point.
  void setOffset(const Eigen::Vector3d& offset) { feature_.setOffset(offset); }
  const Eigen::Vector3d& offset() const { return feature_.offset(); }
  void setBodyFrame(bool body_frame) { feature_.setBodyFrame(body_frame); }
  bool isBodyFrame() const { return feature_.isBodyFrame(); }

  /// e at the last update (base frame).
  const model::Vector6d& error() const { return error_; }
  /// The point frame's pose in the base frame at the last update.
  const Eigen::Isometry3d& pose() const { return feature_.pose(); }
  int link() const { return feature_.link(); }
  /// −1 for the world.
  int baseLink() const { return feature_.baseLink(); }

  // Introspection (Task): the error, the link and its reference in the base frame; trajectories move the
  // reference's position.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }
  std::optional<TrackedPoint> trackedPoint() const override {
    return TrackedPoint{pose().translation(), reference_.translation(), baseLink(), link()};
  }
  void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                         const Eigen::Vector3d& acceleration) override;

 protected:
  void computeAB() override;

 private:
  FrameFeature feature_;
  Eigen::Isometry3d reference_;
  model::Vector6d twist_ref_, acc_ref_, error_;
};

}  // namespace mot::tasks::acceleration

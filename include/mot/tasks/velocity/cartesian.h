#pragma once
// Cartesian: pose of a point of a link (the "distal" link) relative to a base frame (the world, or any link).
//
//     A = J                              6 x nv, rows [linear ; angular], expressed in the base frame
//     b = ξ_ref + λ e                    e = [ p_ref − p ;  log(R_ref Rᵀ) ]                      (6)
//
//  - p (m): position of the point `offset` (link frame) of the distal link, in the base frame;
//    R: orientation of the distal link in the base frame. (p_ref, R_ref) is the reference pose.
//  - Orientation error: the rotation vector log(R_ref Rᵀ) (angle-axis, |·| = angle ≤ π, rad, base frame):
//    the rotation that takes R to R_ref, so that ω = λ e_o makes it decay exponentially along the geodesic;
//    unlike a quaternion-vector error it is exact for large angles.
//  - ξ_ref: feed-forward twist [ṗ_ref (m/s) ; ω_ref (rad/s)] in the base frame (kept until changed).
//  - λ in 1/s (see mot/tasks/task.h). Default λ = 1.
//  - Body-frame option: the rows (A, b, ξ_ref) are expressed in the distal link's frame instead:
//    A = blkdiag(Rᵀ, Rᵀ) J,  b = ξ_ref + λ blkdiag(Rᵀ, Rᵀ) e.  Useful with `%` (e.g. only the link's z axis).
// p, R and J are mot/tasks/frame_feature.h's (the feature acceleration::Cartesian shares): with a base link
// J is the relative Jacobian, and moving the base link (e.g. the floating base) does not change the rows.
// The reference starts at the current pose: update the model before constructing the task.
#include <string_view>

#include "mot/model/model_interface.h"
#include "mot/tasks/frame_feature.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Cartesian : public Task {
 public:
  using Ptr = std::shared_ptr<Cartesian>;

  /// `base_link` = "world" for the world frame (whether or not the model has a link of that name).
  /// Names resolved here (unknown names throw std::invalid_argument with suggestions).
  /// `name`: empty for the link's name.
  Cartesian(model::ModelRef model, std::string_view distal_link, std::string_view base_link = "world",
            std::string name = "");
  /// "x", "y", "z", "rx", "ry", "rz" (the base frame's axes; the link's in body-frame mode).
  std::string rowLabel(int row) const override {
    static const char* const kAxes[6] = {"x", "y", "z", "rx", "ry", "rz"};
    return row >= 0 && row < 6 ? kAxes[row] : Task::rowLabel(row);
  }

  /// Reference pose of the point frame (position of the point, orientation of the link) in the base frame,
  /// held still: the feed-forward twist becomes 0 (a reused task does not keep moving).
  void setReference(const Eigen::Isometry3d& base_T_ref);
  /// ... and feed-forward twist (base frame, or link frame in body-frame mode), m/s and rad/s.
  void setReference(const Eigen::Isometry3d& base_T_ref, const model::Vector6d& twist_ref);
  const Eigen::Isometry3d& reference() const { return reference_; }
  const model::Vector6d& referenceTwist() const { return twist_ref_; }
  /// The reference the task tracked at the last update: reference() moved by a derived task's displacement
  /// (CartesianAdmittance's), else reference() itself.
  const Eigen::Isometry3d& commandedReference() const { return commanded_; }
  /// Reference = current pose, feed-forward twist = 0 (reads the model as last updated).
  void resetReference();

  /// Point on the distal link (link frame, m) whose position is controlled. Default: the link origin.
  void setOffset(const Eigen::Vector3d& offset) { feature_.setOffset(offset); }
  const Eigen::Vector3d& offset() const { return feature_.offset(); }
  void setBodyFrame(bool body_frame) { feature_.setBodyFrame(body_frame); }
  bool isBodyFrame() const { return feature_.isBodyFrame(); }

  /// Pose of the point frame in the base frame and the error e (base frame), at the last update.
  const Eigen::Isometry3d& pose() const { return feature_.pose(); }
  const model::Vector6d& error() const { return error_; }
  /// The distal link.
  int link() const { return feature_.link(); }
  /// -1 for the world.
  int baseLink() const { return feature_.baseLink(); }

  // Introspection (Task): the error, the point and the reference it tracked (commandedReference()), in the
  // base frame; trajectories move reference()'s position.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }
  std::optional<TrackedPoint> trackedPoint() const override {
    return TrackedPoint{pose().translation(), commanded_.translation(), baseLink(), link()};
  }
  void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity, const Eigen::Vector3d&) override;

 protected:
  void computeAB() override;
  /// For derived tasks that move the reference (CartesianAdmittance): before Cartesian::computeAB(), a
  /// displacement δ = [δp ; δθ] (base frame, m and rad) and its rate δ̇; the task then tracks
  /// p_ref + δp, exp(δθ) R_ref with feed-forward ξ_ref + δ̇.
  void setReferenceDisplacement(const model::Vector6d& delta, const model::Vector6d& rate) {
    delta_ = delta;
    delta_rate_ = rate;
  }
  /// Pose of the point frame in the base frame, as computeAB() reads it (for derived tasks, before it).
  void readPose(Eigen::Isometry3d& pose) const { feature_.readPose(pose); }
  const model::ModelInterface& model() const { return model_; }

 private:
  const model::ModelInterface& model_;
  FrameFeature feature_;
  Eigen::Isometry3d reference_ = Eigen::Isometry3d::Identity();
  model::Vector6d twist_ref_ = model::Vector6d::Zero(), error_ = model::Vector6d::Zero();
  Eigen::Isometry3d commanded_ = Eigen::Isometry3d::Identity();
  model::Vector6d delta_ = model::Vector6d::Zero(), delta_rate_ = model::Vector6d::Zero();
};

}  // namespace mot::tasks::velocity

#pragma once
// FrameFeature: the kinematics of a point on a link, seen from a base frame: the one feature under the
// velocity and the acceleration Cartesian tasks, so that both take the same options (a base link, an
// offset, body-frame rows) and mean the same by them.
//
//     p      = the point `offset` (link frame, m) of the link, in the base frame; R its link's orientation
//     J      = 6 x nv, rows [ṗ ; ω] in the base frame:  J = J_link − [ [R o]× J_ω ; 0 ]
//     ẋ      = J v                                   (the point's twist, base frame)
//     J̇v     = the point's classical acceleration at q̈ = 0 (no gravity), base frame
//
// World base (the default): J is the link's Jacobian moved to the point; with a_l, α_l, ω_l the link's
// J̇v and angular velocity (world) and r = R o,
//     J̇v = [ a_l + α_l × r + ω_l × (ω_l × r) ; α_l ].
// A base link b: J is ModelInterface::getRelativeJacobian moved to the point. With the point's world
// quantities (a_p, α, ṗ_w, ω) and the base's (a_b, α_b, ω_b), r = p_w − p_b (world),
//     ẋ   = R_bᵀ [ ṗ_w − ṗ_b − ω_b × r ;  ω − ω_b ]
//     J̇v  = R_bᵀ [ a_p − a_b − α_b × r − 2 ω_b × (ṗ_w − ṗ_b) + ω_b × (ω_b × r) ;  α − α_b − ω_b × (ω − ω_b) ]
// (the derivative of the relative rows at q̈ = 0; tests/tasks/frame_feature_test.cpp checks J and J̇v by
// finite differences). Moving the base link does not change these rows.
//
// Body frame is a property of the task's rows, not of the kinematics: a task in body-frame mode multiplies
// its base-frame rows by blkdiag(Rᵀ, Rᵀ) (rowRotation()). The workspace is sized at construction:
// update() and updateRates() do not allocate.
#include <string_view>

#include "mot/model/model_interface.h"

namespace mot::tasks {

class FrameFeature {
 public:
  /// Unknown links throw std::invalid_argument with the closest names. `base_link` = "world" for the world
  /// frame (whether or not the model has a link of that name).
  FrameFeature(const model::ModelInterface& model, std::string_view link, std::string_view base_link = "world");

  /// The point on the link (link frame, m). Default: the link origin.
  void setOffset(const Eigen::Vector3d& offset);
  const Eigen::Vector3d& offset() const { return offset_; }
  /// Body-frame rows (see above); the feature only stores the choice for its task.
  void setBodyFrame(bool body_frame) { body_frame_ = body_frame; }
  bool isBodyFrame() const { return body_frame_; }

  int link() const { return link_; }
  /// −1 for the world.
  int baseLink() const { return base_; }

  /// The point frame's pose in the base frame (position of the point, orientation of the link), read from
  /// the model as last updated.
  void readPose(Eigen::Isometry3d& pose) const;
  /// pose() and J() at the model's state.
  void update();
  /// twist() and jdotV() at the model's state (after update()).
  void updateRates();

  const Eigen::Isometry3d& pose() const { return pose_; }
  const Eigen::MatrixXd& J() const { return J_; }
  const model::Vector6d& twist() const { return twist_; }
  const model::Vector6d& jdotV() const { return jdot_v_; }
  /// Rᵀ in body-frame mode, else the identity: the rotation a task applies to each 3-row half.
  Eigen::Matrix3d rowRotation() const {
    return body_frame_ ? Eigen::Matrix3d(pose_.linear().transpose()) : Eigen::Matrix3d::Identity();
  }

 private:
  const model::ModelInterface& model_;
  int link_ = -1, base_ = -1;
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  bool body_frame_ = false;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity(), base_pose_ = Eigen::Isometry3d::Identity(),
                    link_pose_ = Eigen::Isometry3d::Identity();
  model::Vector6d twist_ = model::Vector6d::Zero(), jdot_v_ = model::Vector6d::Zero(),
                  base_twist_ = model::Vector6d::Zero(), base_jdot_v_ = model::Vector6d::Zero();
  Eigen::MatrixXd J_;  // 6 x nv
};

}  // namespace mot::tasks

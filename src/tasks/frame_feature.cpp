#include "mot/tasks/frame_feature.h"

#include "mot/common/math.h"

namespace mot::tasks {

FrameFeature::FrameFeature(const model::ModelInterface& model, std::string_view link, std::string_view base_link)
    : model_(model),
      link_(model.linkId(link)),
      base_(base_link == "world" ? -1 : model.linkId(base_link)),
      J_(Eigen::MatrixXd::Zero(6, model.nv())) {}

void FrameFeature::setOffset(const Eigen::Vector3d& offset) { offset_ = offset; }

void FrameFeature::readPose(Eigen::Isometry3d& pose) const {
  if (base_ < 0)
    model_.getPose(link_, pose);
  else
    model_.getPose(link_, base_, pose);
  pose.translation() += pose.linear() * offset_;
}

void FrameFeature::update() {
  readPose(pose_);
  if (base_ < 0)
    model_.getJacobian(link_, J_);
  else
    model_.getRelativeJacobian(link_, base_, J_);
  // The point p = p_link + R o (base frame): ṗ = ṗ_link + ω × (R o) = ṗ_link − [R o]× ω.
  if (!offset_.isZero(0.0)) J_.topRows<3>().noalias() -= skew(pose_.linear() * offset_) * J_.bottomRows<3>();
}

void FrameFeature::updateRates() {
  // The point's world twist and J̇v (the header's first formula).
  model_.getPose(link_, link_pose_);
  model_.getTwist(link_, twist_);
  model_.getJdotTimesV(link_, jdot_v_);
  const Eigen::Vector3d r_o = link_pose_.linear() * offset_;
  const Eigen::Vector3d w = twist_.tail<3>();
  twist_.head<3>() += w.cross(r_o);
  jdot_v_.head<3>() += jdot_v_.tail<3>().cross(r_o) + w.cross(w.cross(r_o));
  if (base_ < 0) return;
  // Relative to the base link, in its frame (the header's second formula).
  model_.getPose(base_, base_pose_);
  model_.getTwist(base_, base_twist_);
  model_.getJdotTimesV(base_, base_jdot_v_);
  const Eigen::Matrix3d Rb = base_pose_.linear();
  const Eigen::Vector3d r = link_pose_.translation() + r_o - base_pose_.translation();
  const Eigen::Vector3d r_dot = twist_.head<3>() - base_twist_.head<3>();
  const Eigen::Vector3d wb = base_twist_.tail<3>(), w_rel = w - wb;
  const Eigen::Vector3d a = jdot_v_.head<3>() - base_jdot_v_.head<3>() - base_jdot_v_.tail<3>().cross(r) -
                            2.0 * wb.cross(r_dot) + wb.cross(wb.cross(r));
  const Eigen::Vector3d alpha = jdot_v_.tail<3>() - base_jdot_v_.tail<3>() - wb.cross(w_rel);
  jdot_v_.head<3>().noalias() = Rb.transpose() * a;
  jdot_v_.tail<3>().noalias() = Rb.transpose() * alpha;
  twist_.head<3>().noalias() = Rb.transpose() * (r_dot - wb.cross(r));
  twist_.tail<3>().noalias() = Rb.transpose() * w_rel;
}

}  // namespace mot::tasks

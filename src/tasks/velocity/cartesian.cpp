#include "mot/tasks/velocity/cartesian.h"
#include "mot/common/checks.h"

#include "velocity_utils.h"
#include "mot/common/shared_owner.h"

namespace mot::tasks::velocity {

Cartesian::Cartesian(std::string name, const model::ModelInterface& model, std::string_view distal_link,
                     std::string_view base_link)
    : Task(std::move(name), 6, model.nv()), model_(model) {
  setBlocks({{kVelocityBlock, model.nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(ownerOf(model, "task '" + this->name() + "'", "model"));
  distal_ = model.linkId(distal_link);
  base_ = base_link == "world" ? -1 : model.linkId(base_link);
  J_.setZero(6, model.nv());
  resetReference();
}

void Cartesian::setReference(const Eigen::Isometry3d& base_T_ref) {
  requireFinite(base_T_ref.matrix(), "velocity::Cartesian", name(), "the pose reference");
  reference_ = base_T_ref;
  commanded_ = reference_;
  twist_ref_.setZero();  // a pose alone is a still target: no feed-forward left over from an earlier call
}

void Cartesian::setReference(const Eigen::Isometry3d& base_T_ref, const model::Vector6d& twist_ref) {
  requireFinite(base_T_ref.matrix(), "velocity::Cartesian", name(), "the pose reference");
  requireFinite(twist_ref, "velocity::Cartesian", name(), "the twist reference");
  reference_ = base_T_ref;
  commanded_ = reference_;
  twist_ref_ = twist_ref;
}

void Cartesian::setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity, const Eigen::Vector3d&) {
  Eigen::Isometry3d T = reference_;
  T.translation() = p;
  model::Vector6d twist = model::Vector6d::Zero();
  twist.head<3>() = velocity;
  setReference(T, twist);
}

void Cartesian::resetReference() {
  readPose(reference_);
  twist_ref_.setZero();
  commanded_ = reference_;
}

void Cartesian::setOffset(const Eigen::Vector3d& offset) { offset_ = offset; }

void Cartesian::readPose(Eigen::Isometry3d& pose) const {
  if (base_ < 0)
    model_.getPose(distal_, pose);
  else
    model_.getPose(distal_, base_, pose);
  pose.translation() += pose.linear() * offset_;
}

void Cartesian::computeAB() {
  readPose(pose_);
  if (base_ < 0)
    model_.getJacobian(distal_, J_);
  else
    model_.getRelativeJacobian(distal_, base_, J_);
  // Point p = p_link + R·offset: ṗ = v_link + ω × (R·offset) = v_link − [R·offset]× ω.
  const Eigen::Vector3d r = pose_.linear() * offset_;
  if (!offset_.isZero(0.0)) J_.topRows<3>().noalias() -= skew(r) * J_.bottomRows<3>();

  commanded_ = reference_;
  if (!delta_.isZero(0.0)) {
    commanded_.translation() += delta_.head<3>();
    commanded_.linear() = rotationExp(delta_.tail<3>()) * reference_.linear();
  }
  error_.head<3>() = commanded_.translation() - pose_.translation();
  error_.tail<3>() = rotationLog(commanded_.linear() * pose_.linear().transpose());

  if (!body_frame_) {
    A_ = J_;
    b_ = twist_ref_ + delta_rate_ + lambda_ * error_;
  } else {
    const Eigen::Matrix3d Rt = pose_.linear().transpose();
    A_.topRows<3>().noalias() = Rt * J_.topRows<3>();
    A_.bottomRows<3>().noalias() = Rt * J_.bottomRows<3>();
    // The displacement's rate is in the base frame, the body-frame feed-forward in the link's.
    b_.head<3>() = twist_ref_.head<3>() + Rt * (delta_rate_.head<3>() + lambda_ * error_.head<3>());
    b_.tail<3>() = twist_ref_.tail<3>() + Rt * (delta_rate_.tail<3>() + lambda_ * error_.tail<3>());
  }
}

}  // namespace mot::tasks::velocity

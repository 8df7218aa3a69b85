#include "mot/tasks/velocity/cartesian.h"
#include "mot/common/names.h"
#include "mot/common/checks.h"

#include "velocity_utils.h"

namespace mot::tasks::velocity {

Cartesian::Cartesian(model::ModelRef model, std::string_view distal_link, std::string_view base_link,
                     std::string name)
    : Task(orLinkName(std::move(name), distal_link), 6, model->nv()),
      model_(model),
      feature_(model, distal_link, base_link) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  feature_.update();  // pose() is the current one from construction on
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
  // A trajectory's velocity is base-frame; body-frame rows take it in the link's axes (at the last update).
  twist.head<3>() = feature_.rowRotation() * velocity;
  setReference(T, twist);
}

void Cartesian::resetReference() {
  readPose(reference_);
  twist_ref_.setZero();
  commanded_ = reference_;
}

void Cartesian::computeAB() {
  feature_.update();
  const Eigen::Isometry3d& pose = feature_.pose();
  const Eigen::MatrixXd& J = feature_.J();

  commanded_ = reference_;
  if (!delta_.isZero(0.0)) {
    commanded_.translation() += delta_.head<3>();
    commanded_.linear() = rotationExp(delta_.tail<3>()) * reference_.linear();
  }
  error_.head<3>() = commanded_.translation() - pose.translation();
  error_.tail<3>() = rotationLog(commanded_.linear() * pose.linear().transpose());

  if (!feature_.isBodyFrame()) {
    A_ = J;
    b_ = twist_ref_ + delta_rate_ + lambda_ * error_;
  } else {
    const Eigen::Matrix3d Rt = feature_.rowRotation();
    A_.topRows<3>().noalias() = Rt * J.topRows<3>();
    A_.bottomRows<3>().noalias() = Rt * J.bottomRows<3>();
    // The displacement's rate is in the base frame, the body-frame feed-forward in the link's.
    b_.head<3>() = twist_ref_.head<3>() + Rt * (delta_rate_.head<3>() + lambda_ * error_.head<3>());
    b_.tail<3>() = twist_ref_.tail<3>() + Rt * (delta_rate_.tail<3>() + lambda_ * error_.tail<3>());
  }
}

}  // namespace mot::tasks::velocity

#include "mot/tasks/velocity/cartesian_admittance.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "mot/common/names.h"
#include "velocity_utils.h"

namespace mot::tasks::velocity {

namespace {

void checkPerAxis(const model::Vector6d& x, const std::string& task, const char* what) {
  if (!x.allFinite() || (x.array() < 0).any())
    throw std::invalid_argument("CartesianAdmittance '" + task + "': " + what + " must be finite and >= 0 on every axis");
}

// diag(d) in the frame whose axes are R's columns: R diag(d) Rᵀ.
Eigen::Matrix3d rotatedDiagonal(const Eigen::Matrix3d& R, const Eigen::Vector3d& d) {
  return R * d.asDiagonal() * R.transpose();
}

}  // namespace

CartesianAdmittance::CartesianAdmittance(model::ModelRef model, std::string_view distal_link,
                                         std::string_view sensor_link, double dt, std::string_view base_link,
                                         std::string name)
    : Cartesian(model, distal_link, base_link, std::move(name)), dt_(dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("CartesianAdmittance '" + this->name() + "': dt must be finite and > 0");
  const auto& sensors = model->forceTorqueSensors();
  if (!sensors.empty()) {
    try {
      findNameOrThrow(sensor_link, sensors, "force-torque sensor");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("CartesianAdmittance '" + this->name() + "': " + e.what() +
                                  " (the SRDF group force_torque_sensors)");
    }
  }
  sensor_ = model->linkId(sensor_link);
  sensor_name_ = std::string(sensor_link);
  setCutoffFrequency(cutoff_);
}

void CartesianAdmittance::setCompliance(const model::Vector6d& compliance) {
  checkPerAxis(compliance, name(), "the compliance");
  C_ = compliance;
}

void CartesianAdmittance::setStiffness(const model::Vector6d& stiffness) {
  checkPerAxis(stiffness, name(), "the stiffness");
  K_ = stiffness;
}

void CartesianAdmittance::setCutoffFrequency(double hz) {
  if (!(hz > 0))
    throw std::invalid_argument("CartesianAdmittance '" + name() + "': the cut-off frequency must be > 0 Hz (inf: no filter)");
  cutoff_ = hz;
  alpha_ = std::isinf(hz) ? 1.0 : 1.0 - std::exp(-2.0 * M_PI * hz * dt_);
}

void CartesianAdmittance::setWrenchReference(const model::Vector6d& w_ref) {
  if (!w_ref.allFinite()) throw std::invalid_argument("CartesianAdmittance '" + name() + "': the wrench reference is not finite");
  w_ref_ = w_ref;
}

void CartesianAdmittance::setMeasuredWrench(const model::Vector6d& w_sensor) {
  if (!w_sensor.allFinite())
    throw std::invalid_argument("CartesianAdmittance '" + name() + "': the measured wrench of '" + sensor_name_ + "' is not finite");
  w_meas_ = w_sensor;
}

void CartesianAdmittance::setSensed(const Eigen::Ref<const Eigen::VectorXd>& wrench) {
  if (wrench.size() != 6)
    throw std::invalid_argument("CartesianAdmittance '" + name() + "': a wrench has 6 entries, not " +
                                std::to_string(wrench.size()));
  setMeasuredWrench(wrench);
}

std::vector<std::string> CartesianAdmittance::signalNames() const {
  return {"wrench_fx", "wrench_fy", "wrench_fz", "wrench_tx", "wrench_ty", "wrench_tz"};
}

void CartesianAdmittance::resetAdmittance() {
  w_filtered_.setZero();
  w_task_.setZero();
  delta_.setZero();
  committed_w_filtered_.setZero();
  committed_delta_.setZero();
  setReferenceDisplacement(delta_, delta_);
}

void CartesianAdmittance::computeAB() {
  w_filtered_ = committed_w_filtered_ + alpha_ * (w_meas_ - committed_w_filtered_);

  // The sensor's wrench at the task's point, world axes, then base axes.
  Eigen::Isometry3d world_T_sensor, base_T_point, world_T_base = Eigen::Isometry3d::Identity();
  model().getPose(sensor_, world_T_sensor);
  readPose(base_T_point);
  if (baseLink() >= 0) model().getPose(baseLink(), world_T_base);
  const Eigen::Vector3d p_point = world_T_base * base_T_point.translation();
  const Eigen::Vector3d f = world_T_sensor.linear() * w_filtered_.head<3>();
  const Eigen::Vector3d tau =
      world_T_sensor.linear() * w_filtered_.tail<3>() + (world_T_sensor.translation() - p_point).cross(f);
  const Eigen::Matrix3d Rb = world_T_base.linear();
  w_task_.head<3>() = Rb.transpose() * f;
  w_task_.tail<3>() = Rb.transpose() * tau;

  // The admittance, per 3-block, in base axes (body-frame mode: C and K along the link's axes).
  const Eigen::Matrix3d R = isBodyFrame() ? Eigen::Matrix3d(base_T_point.linear()) : Eigen::Matrix3d::Identity();
  model::Vector6d rate;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Matrix3d C = rotatedDiagonal(R, C_.segment<3>(3 * k)), K = rotatedDiagonal(R, K_.segment<3>(3 * k));
    const Eigen::Vector3d dw = w_task_.segment<3>(3 * k) - R * w_ref_.segment<3>(3 * k);
    const Eigen::Vector3d old = committed_delta_.segment<3>(3 * k);
    const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() + dt_ * C * K;
    delta_.segment<3>(3 * k) = M.partialPivLu().solve(old + dt_ * (C * dw));
    rate.segment<3>(3 * k) = (delta_.segment<3>(3 * k) - old) / dt_;
  }
  if (isBodyFrame()) {  // the reported wrench in the task's axes
    w_task_.head<3>() = R.transpose() * w_task_.head<3>();
    w_task_.tail<3>() = R.transpose() * w_task_.tail<3>();
  }
  setReferenceDisplacement(delta_, rate);
  Cartesian::computeAB();
}

void CartesianAdmittance::afterSolve(const Eigen::Ref<const Eigen::VectorXd>&) {
  committed_w_filtered_ = w_filtered_;
  committed_delta_ = delta_;
}

}  // namespace mot::tasks::velocity

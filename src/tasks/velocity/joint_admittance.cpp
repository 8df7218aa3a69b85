#include "mot/tasks/velocity/joint_admittance.h"

#include <cmath>
#include <stdexcept>

namespace mot::tasks::velocity {

JointAdmittance::JointAdmittance(model::ModelRef model, double dt, std::string name,
                                 Coordinates coordinates, Measurement measurement)
    : Postural(model, std::move(name), coordinates), dt_(dt), measurement_(measurement) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("JointAdmittance '" + this->name() + "': dt must be finite and > 0");
  first_ = model->isFloatingBase() ? 6 : 0;
  const int nv = model->nv();
  for (Eigen::VectorXd* x : {&c_joint_, &k_joint_, &tau_ref_, &tau_meas_, &tau_filtered_, &h_, &delta_, &rate_,
                              &committed_tau_filtered_, &committed_delta_})
    x->setZero(nv);
  setCutoffFrequency(cutoff_);
}

void JointAdmittance::checkSize(const Eigen::Ref<const Eigen::VectorXd>& x, const char* what) const {
  if (x.size() != model().nv())
    throw std::invalid_argument("JointAdmittance '" + name() + "': " + what + " must have size nv = " +
                                std::to_string(model().nv()) + ", not " + std::to_string(x.size()));
  if (!x.allFinite()) throw std::invalid_argument("JointAdmittance '" + name() + "': " + what + " is not finite");
}

void JointAdmittance::setCompliance(const Eigen::Ref<const Eigen::VectorXd>& compliance) {
  checkSize(compliance, "the compliance");
  if ((compliance.array() < 0).any()) throw std::invalid_argument("JointAdmittance '" + name() + "': the compliance must be >= 0");
  if (first_ > 0 && !compliance.head(first_).isZero(0.0))
    throw std::invalid_argument("JointAdmittance '" + name() + "': the floating base has no compliance (its 6 entries must be 0)");
  c_joint_ = compliance;
}

void JointAdmittance::setStiffness(const Eigen::Ref<const Eigen::VectorXd>& stiffness) {
  checkSize(stiffness, "the stiffness");
  if ((stiffness.array() < 0).any()) throw std::invalid_argument("JointAdmittance '" + name() + "': the stiffness must be >= 0");
  k_joint_ = stiffness;
}

void JointAdmittance::setCutoffFrequency(double hz) {
  if (!(hz > 0))
    throw std::invalid_argument("JointAdmittance '" + name() + "': the cut-off frequency must be > 0 Hz (inf: no filter)");
  cutoff_ = hz;
  alpha_ = std::isinf(hz) ? 1.0 : 1.0 - std::exp(-2.0 * M_PI * hz * dt_);
}

void JointAdmittance::setTorqueReference(const Eigen::Ref<const Eigen::VectorXd>& tau_ref) {
  checkSize(tau_ref, "the torque reference");
  tau_ref_ = tau_ref;
}

void JointAdmittance::setMeasuredTorque(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  checkSize(tau, "the measured torque");
  tau_meas_ = tau;
}

void JointAdmittance::resetAdmittance() {
  tau_filtered_.setZero();
  delta_.setZero();
  rate_.setZero();
  committed_tau_filtered_.setZero();
  committed_delta_.setZero();
  setReferenceDisplacement(delta_, rate_);
}

void JointAdmittance::computeAB() {
  // τ_e into h_ (its buffer), then the filter.
  if (measurement_ == Measurement::JointTorque) {
    model().getNonlinearTerms(h_);
    h_ -= tau_meas_;
  } else {
    h_ = tau_meas_;
  }
  h_.head(first_).setZero();
  tau_filtered_ = committed_tau_filtered_ + alpha_ * (h_ - committed_tau_filtered_);
  for (int i = first_; i < model().nv(); ++i) {
    const double old = committed_delta_[i];
    delta_[i] = (old + dt_ * c_joint_[i] * (tau_filtered_[i] - tau_ref_[i])) / (1.0 + dt_ * c_joint_[i] * k_joint_[i]);
    rate_[i] = (delta_[i] - old) / dt_;
  }
  setReferenceDisplacement(delta_, rate_);
  Postural::computeAB();
}

void JointAdmittance::afterSolve(const Eigen::Ref<const Eigen::VectorXd>&) {
  committed_tau_filtered_ = tau_filtered_;
  committed_delta_ = delta_;
}

}  // namespace mot::tasks::velocity

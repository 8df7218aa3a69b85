#include "mot/constraints/velocity/torque_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"
#include "mot/constraints/limit_checks.h"

namespace mot::constraints::velocity {

TorqueLimits::TorqueLimits(model::ModelRef model, double dt, double scale,
                           std::vector<std::string> wrench_links, std::string name, bool require_urdf_limits)
    : Constraint(std::move(name), model->nv(), model->nu(), false), model_(model), dt_(dt), scale_(scale) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  const std::string who = "TorqueLimits '" + this->name() + "': ";
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument(who + "dt must be finite and > 0");
  if (!(scale > 0) || !std::isfinite(scale)) throw std::invalid_argument(who + "scale must be finite and > 0");
  first_ = model->isFloatingBase() ? 6 : 0;
  const int nv = model->nv();
  limits_ = Eigen::VectorXd::Constant(nv, kInf);
  for (int i = first_; i < nv; ++i) {
    const double e = model->effortMax()[i];
    if (std::isfinite(e) && e > 0)
      limits_[i] = e;
    else if (require_urdf_limits)
      throw std::invalid_argument(who + "joint '" + model->jointNameOfV(i) +
                                  "' has no effort limit in the model file: give the limits (setLimits, YAML `limits`)");
  }
  limits_ *= scale_;
  for (auto& link : wrench_links) {
    wrench_links_.push_back(model->linkId(link));  // unknown names: suggestions
    wrench_names_.push_back(link);
  }
  wrenches_.assign(wrench_links_.size(), model::Vector6d::Zero());
  previous_.setZero(nv);
  c_.setZero(nv);
  h_.setZero(nv);
  tau_scratch_.setZero(nv);
  M_.setZero(nv, nv);
  J_.setZero(6, nv);
}

void TorqueLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& limits) {
  // The same validation as acceleration::TorqueLimits' (mot/constraints/limit_checks.h).
  checkMagnitudeLimits(model_.vNames(), limits, "velocity::TorqueLimits '" + name() + "'", "torque limit", true, first_);
  limits_ = scale_ * limits;
  limits_.head(first_).setConstant(kInf);
}

void TorqueLimits::setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != model_.nv() || !x.allFinite())
    throw std::invalid_argument("TorqueLimits '" + name() + "': the previous solution must be finite, of size nv");
  previous_ = x;
}

void TorqueLimits::setExternalWrench(int i, const model::Vector6d& wrench) {
  if (i < 0 || i >= static_cast<int>(wrenches_.size()))
    throw std::invalid_argument("TorqueLimits '" + name() + "': no wrench link " + std::to_string(i));
  if (!wrench.allFinite())
    throw std::invalid_argument("TorqueLimits '" + name() + "': the wrench on '" + wrench_names_[static_cast<std::size_t>(i)] +
                                "' is not finite");
  wrenches_[static_cast<std::size_t>(i)] = wrench;
}

void TorqueLimits::computeConstraint() {
  estimate();
  const int nu = model_.nu();
  A_ = M_.bottomRows(nu) / dt_;
  // The joints' damping at the commanded velocity (mot/dynamics/inverse_dynamics.h): τ also carries D v.
  A_.rightCols(nu).diagonal() += model_.jointDamping().tail(nu);
  lA_ = -limits_.tail(nu) - c_.tail(nu);
  uA_ = limits_.tail(nu) - c_.tail(nu);
}

void TorqueLimits::estimate() {
  model_.getInertiaMatrix(M_);
  model_.getNonlinearTerms(h_);
  // c = h − M v_prev/dt − Σ Jᵀ w, so that τ(v) = (M/dt) v + c.
  tau_scratch_.noalias() = M_ * previous_;
  c_ = h_ - tau_scratch_ / dt_;
  for (std::size_t i = 0; i < wrenches_.size(); ++i) {
    if (wrenches_[i].isZero(0.0)) continue;
    model_.getJacobian(wrench_links_[i], J_);
    c_.noalias() -= J_.transpose() * wrenches_[i];
  }
}

void TorqueLimits::torque(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> tau) const {
  tau.noalias() = M_ * v;
  tau /= dt_;
  tau += c_;
  tau += model_.jointDamping().cwiseProduct(v);
  tau.head(first_).setZero();
}

double TorqueLimits::load(const Eigen::Ref<const Eigen::VectorXd>& v) const {
  torque(v, tau_scratch_);
  double worst = 0.0;
  for (int i = first_; i < model_.nv(); ++i)
    if (std::isfinite(limits_[i])) worst = std::max(worst, std::abs(tau_scratch_[i]) / limits_[i]);
  return worst;
}

}  // namespace mot::constraints::velocity

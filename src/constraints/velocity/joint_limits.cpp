#include "mot/constraints/velocity/joint_limits.h"

#include <stdexcept>

namespace mot::constraints::velocity {

JointLimits::JointLimits(const model::ModelInterface& model, double dt, double gain, std::string name)
    : Constraint(std::move(name), model.nv(), 0, true), model_(model), dt_(1.0), gain_(1.0) {
  setDt(dt);
  setGain(gain);
  q_min_ = model.qMin();
  q_max_ = model.qMax();
}

void JointLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& q_min, const Eigen::Ref<const Eigen::VectorXd>& q_max) {
  if (q_min.size() != model_.nq() || q_max.size() != model_.nq())
    throw std::invalid_argument("JointLimits '" + name() + "': limits must have size nq = " + std::to_string(model_.nq()));
  q_min_ = q_min;
  q_max_ = q_max;
}

void JointLimits::setGain(double gain) {
  if (!(gain > 0.0 && gain <= 1.0)) throw std::invalid_argument("JointLimits '" + name() + "': gain must be in (0, 1]");
  gain_ = gain;
}

void JointLimits::setDt(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("JointLimits '" + name() + "': dt must be > 0");
  dt_ = dt;
}

void JointLimits::computeConstraint() {
  const Eigen::VectorXd& q = model_.getJointPosition();
  const int first = model_.isFloatingBase() ? 6 : 0;
  const int offset = model_.nq() - model_.nv();
  const double k = gain_ / dt_;
  for (int i = first; i < model_.nv(); ++i) {
    // ±∞ limits stay ±∞.
    lower_[i] = k * (q_min_[i + offset] - q[i + offset]);
    upper_[i] = k * (q_max_[i + offset] - q[i + offset]);
  }
}

}  // namespace mot::constraints::velocity

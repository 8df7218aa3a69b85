#include "mot/constraints/velocity/joint_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mot/constraints/limit_checks.h"

namespace mot::constraints::velocity {

JointLimits::JointLimits(model::ModelRef model, double dt, double gain, std::string name)
    : Constraint(std::move(name), model->nv(), 0, true), model_(model), dt_(1.0), gain_(1.0) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  setDt(dt);
  setGain(gain);
  q_min_ = model->qMin();
  q_max_ = model->qMax();
  a_max_.setConstant(model->nv(), std::numeric_limits<double>::infinity());
  q_cmd_ = model->getJointPosition();
}

void JointLimits::setAccelerationLimits(const Eigen::Ref<const Eigen::VectorXd>& a_max) {
  checkMagnitudeLimits(model_.vNames(), a_max, "JointLimits '" + name() + "'", "acceleration limit", true,
                       model_.isFloatingBase() ? 6 : 0);
  a_max_ = a_max;
}

void JointLimits::setBoundCommand(bool on) {
  bound_command_ = on;
  command_synced_ = false;
}

void JointLimits::afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (!bound_command_ || !command_synced_) return;
  if (x.size() != model_.nv()) throw std::invalid_argument("JointLimits '" + name() + "': the applied x must have size nv");
  const int first = model_.isFloatingBase() ? 6 : 0, offset = model_.nq() - model_.nv();
  for (int i = first; i < model_.nv(); ++i) q_cmd_[i + offset] += x[i] * dt_;
}

void JointLimits::setAccelerationLimits(double a_max) {
  setAccelerationLimits(Eigen::VectorXd::Constant(model_.nv(), a_max));
}

void JointLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& q_min, const Eigen::Ref<const Eigen::VectorXd>& q_max) {
  checkPositionLimits(model_, q_min, q_max, "JointLimits '" + name() + "'");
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
  if (bound_command_) {
    const Eigen::VectorXd& q_model = model_.getJointPosition();
    const int start = model_.isFloatingBase() ? 7 : 0;
    if (command_synced_) {
      for (int i = start; i < model_.nq(); ++i)
        if (std::abs(q_model[i] - q_cmd_[i]) > kResyncDistance) command_synced_ = false;
    }
    if (!command_synced_) {
      q_cmd_ = q_model;
      command_synced_ = true;
    }
  }
  const Eigen::VectorXd& q = bound_command_ ? q_cmd_ : model_.getJointPosition();
  const int first = model_.isFloatingBase() ? 6 : 0;
  const int offset = model_.nq() - model_.nv();
  const double k = gain_ / dt_;
  for (int i = first; i < model_.nv(); ++i) {
    // ±∞ limits stay ±∞.
    const double to_max = q_max_[i + offset] - q[i + offset], to_min = q[i + offset] - q_min_[i + offset];
    lower_[i] = -k * to_min;
    upper_[i] = k * to_max;
    const double a = a_max_[i];
    if (std::isfinite(a)) {
      // Stoppable before the limit braking at a from the next cycle (see the header); a joint already past
      // a limit keeps the push-back bound above.
      const double ad = a * dt_;
      if (std::isfinite(to_max)) upper_[i] = std::min(upper_[i], -ad + std::sqrt(ad * ad + 2.0 * a * std::max(to_max, 0.0)));
      if (std::isfinite(to_min)) lower_[i] = std::max(lower_[i], ad - std::sqrt(ad * ad + 2.0 * a * std::max(to_min, 0.0)));
      // Past a limit (a measured state: servo overshoot, sensor noise) the push-back is gentle, at most
      // a·dt in speed: returning within one cycle would kick the joint by far more than a_max.
      if (to_max < 0) upper_[i] = std::max(upper_[i], -ad);
      if (to_min < 0) lower_[i] = std::min(lower_[i], ad);
      if (lower_[i] > upper_[i]) {  // past both (a limit range narrower than the overshoot): stay
        lower_[i] = std::min(lower_[i], 0.0);
        upper_[i] = std::max(upper_[i], 0.0);
      }
    }
  }
}

}  // namespace mot::constraints::velocity

#include "mot/constraints/acceleration/joint_limits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mot/constraints/limit_checks.h"

namespace mot::constraints::acceleration {
namespace {

// The largest u whose successor is viable at an upper limit `room` = q_max − q ahead (see the header).
double viableUpper(double room, double v, double dt, double a_max) {
  // q⁺ ≤ q_max, and q + v⁺·dt ≤ q_max (the end velocity does not point past the limit): the first alone lets
  // a joint pushed outward at its limit leave every period at +v and come back at −v, v⁺ = −v forever (the
  // two-cycle chatter mot run found on COMAN's elbows); the second makes it arrive with v⁺ = 0, and is the
  // position a semi-implicit Euler step (MuJoCo's) reaches. Before the limit the second is the tighter one.
  const double ahead = room - v * dt;
  const double position = (ahead >= 0 ? 1.0 : 2.0) * ahead / (dt * dt);
  const double a = dt * dt, b = dt * (2.0 * v + a_max * dt), c = v * v - 2.0 * a_max * (room - v * dt);
  const double disc = b * b - 4.0 * a * c;
  const double viable = disc >= 0 ? (-b + std::sqrt(disc)) / (2.0 * a) : -a_max;
  return std::min(position, viable);
}

}  // namespace

JointLimits::JointLimits(model::ModelRef model, double dt, double a_max, std::string name)
    : JointLimits(model, dt, Eigen::VectorXd::Constant(model->nv(), a_max), std::move(name)) {}

JointLimits::JointLimits(model::ModelRef model, double dt, const Eigen::Ref<const Eigen::VectorXd>& a_max,
                         std::string name)
    : Constraint(std::move(name), model->nv(), 0, true),
      model_(model),
      dt_(dt),
      first_(model->isFloatingBase() ? 6 : 0),
      a_max_(a_max),
      q_min_(model->qMin()),
      q_max_(model->qMax()) {
  keepAlive(model.ptr());
  setBlocks({{kAccelerationBlock, model->nv()}});
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("acceleration::JointLimits '" + this->name() + "': dt must be finite and > 0");
  if (a_max.size() != model->nv())
    throw std::invalid_argument("acceleration::JointLimits '" + this->name() + "': a_max must have size nv = " +
                                std::to_string(model->nv()));
  for (int i = first_; i < model->nv(); ++i)
    if (!(a_max[i] > 0) || !std::isfinite(a_max[i]))
      throw std::invalid_argument("acceleration::JointLimits '" + this->name() + "': a_max of '" +
                                  model->jointNameOfV(i) + "' must be finite and > 0");
}

void JointLimits::setLimits(const Eigen::Ref<const Eigen::VectorXd>& q_min, const Eigen::Ref<const Eigen::VectorXd>& q_max) {
  checkPositionLimits(model_, q_min, q_max, "acceleration::JointLimits '" + name() + "'");
  q_min_ = q_min;
  q_max_ = q_max;
}

void JointLimits::computeConstraint() {
  const int offset = model_.nq() - model_.nv();
  const auto& q = model_.getJointPosition();
  const auto& v = model_.getJointVelocity();
  for (int i = first_; i < model_.nv(); ++i) {
    const int iq = i + offset;
    const double a = a_max_[i];
    double hi = std::isfinite(q_max_[iq]) ? viableUpper(q_max_[iq] - q[iq], v[i], dt_, a) : a * 1e6;
    // The lower limit is the upper one of the mirrored joint (q → −q, v → −v, u → −u).
    double lo = std::isfinite(q_min_[iq]) ? -viableUpper(q[iq] - q_min_[iq], -v[i], dt_, a) : -a * 1e6;
    // Not viable (past a limit, too fast to stop): brake at a_max, not harder, until the joint moves back
    // inward at a_max·dt or faster; from then on it may only not accelerate outward.
    if (hi < -a) hi = v[i] > -a * dt_ ? -a : 0.0;
    if (lo > a) lo = v[i] < a * dt_ ? a : 0.0;
    if (lo > hi) lo = hi = 0.5 * (lo + hi);
    if (!std::isfinite(q_max_[iq])) hi = std::numeric_limits<double>::infinity();
    if (!std::isfinite(q_min_[iq])) lo = -std::numeric_limits<double>::infinity();
    lower_[i] = lo;
    upper_[i] = hi;
  }
}

}  // namespace mot::constraints::acceleration

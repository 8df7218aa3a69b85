#pragma once
// BoxWithin: what AccelerationLimits and JerkLimits share. A bound box per velocity coordinate,
//
//     centre_i − limit_i·scale ≤ v_i ≤ centre_i + limit_i·scale        (the derived class gives centre, scale)
//
// that yields to the bound constraints it is built "within": they are its children (updated first), and the
// box is clamped into each of their intervals in turn, so it is never empty and never contradicts them
// (see acceleration_limits.h for why and what yielding means). A scalar limit applies to the joints; the
// floating base's six coordinates are then free.
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class BoxWithin : public Constraint {
 public:
  /// Per velocity coordinate (size nv, > 0, +∞ = free).
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& limits);
  const Eigen::VectorXd& limits() const { return limits_; }
  double dt() const { return dt_; }

  const std::vector<Constraint::Ptr>& childConstraints() const override { return within_; }
  /// Coordinates whose box had to yield to the `within` bounds at the last update.
  int exceeded() const { return exceeded_; }

 protected:
  /// `kind` names the type in messages. Throws std::invalid_argument on dt ≤ 0, limit ≤ 0, or a `within`
  /// constraint that is null, has no bounds or another number of variables.
  BoxWithin(const char* kind, model::ModelRef model, double dt, double limit,
            std::vector<Constraint::Ptr> within, std::string name);
  /// Sets the bounds to centre ± limits·scale, clamped within. No allocation.
  void computeBox(const Eigen::VectorXd& centre, double scale);
  /// "<kind> '<name>'", for messages.
  std::string who() const;

 private:
  const char* kind_;
  double dt_;
  Eigen::VectorXd limits_;
  std::vector<Constraint::Ptr> within_;
  int exceeded_ = 0;
};

}  // namespace mot::constraints::velocity

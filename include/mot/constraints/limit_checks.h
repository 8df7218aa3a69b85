#pragma once
// One validation of joint limits for every family (velocity and acceleration JointLimits, VelocityLimits,
// JointLimits' viability accelerations): a size, a NaN, an inverted or negative limit is refused where it
// enters, naming the constraint and the coordinate, so that it never reaches a solve as a bound that holds
// nothing (a NaN bound) or cannot hold (lower > upper).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mot/model/model_interface.h"

namespace mot::constraints {

/// q_min, q_max: size nq; on every joint coordinate (not the floating base's 7) not NaN and q_min ≤ q_max
/// (±∞: unlimited). Throws std::invalid_argument("<who>: ...") naming the coordinate as qNames() does.
void checkPositionLimits(const model::ModelInterface& model, const Eigen::Ref<const Eigen::VectorXd>& q_min,
                         const Eigen::Ref<const Eigen::VectorXd>& q_max, const std::string& who);

/// A magnitude per velocity coordinate (a velocity, an acceleration limit): one per name of `v_names` (the
/// model's vNames()), not NaN, ≥ 0 (> 0 when `positive`), +∞ allowed, from coordinate `first` on (6: a
/// constraint that ignores the floating base's entries). `what` names it ("velocity limit").
void checkMagnitudeLimits(const std::vector<std::string>& v_names, const Eigen::Ref<const Eigen::VectorXd>& limits,
                          const std::string& who, const char* what, bool positive, int first = 0);

}  // namespace mot::constraints

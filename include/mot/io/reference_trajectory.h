#pragma once
// Reference trajectories of a problem file's run: a position offset ramped in over a time window, with the
// ramp's feed-forward velocity (velocity tasks' references are per second, see mot/tasks/task.h):
//
//     s(t) = profile((t − start) / duration)   clamped to [0, 1]     (s = 0 before the window, 1 after)
//     p_ref(t) = p_0 + offset · s(t),     ṗ_ref(t) = offset · ṡ(t)    (ṡ = 0 outside the window)
//
// profile: minimum_jerk  s = 10σ³ − 15σ⁴ + 6σ⁵   (zero velocity and acceleration at both ends)
//          linear        s = σ
// p_0 is the task's reference when the problem was loaded (the CoM, or the Cartesian task's position, at the
// initial configuration, or the `reference` given in the file). Several ramps on one task add up.
#include <string>

namespace mot::io {

enum class RampProfile { MinimumJerk, Linear };

struct Ramp {
  std::string task;                      ///< a CoM or Cartesian task of the file (resolved at load)
  double offset[3] = {0, 0, 0};          ///< m (world, or the Cartesian task's base frame)
  double start = 0, duration = 1;        ///< s; duration > 0
  RampProfile profile = RampProfile::MinimumJerk;

  /// s(t), and ṡ(t) in `rate` (1/s).
  double evaluate(double t, double& rate) const;
  /// ... and s̈(t) in `acceleration` (1/s²; the acceleration tasks' feed-forward).
  double evaluate(double t, double& rate, double& acceleration) const;
};

}  // namespace mot::io

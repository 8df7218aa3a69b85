#include "mot/io/reference_trajectory.h"

#include <algorithm>

namespace mot::io {

double Ramp::evaluate(double t, double& rate) const {
  const double elapsed = t - start;
  const double s = std::min(std::max(elapsed / duration, 0.0), 1.0);
  if (profile == RampProfile::Linear) {
    rate = elapsed >= 0 && elapsed < duration ? 1.0 / duration : 0.0;
    return s;
  }
  // Written term by term as in examples/squat_paper.cpp, so that a file reproduces that program bit for bit.
  rate = elapsed < duration ? (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / duration : 0.0;
  return 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
}

double Ramp::evaluate(double t, double& rate, double& acceleration) const {
  const double value = evaluate(t, rate);
  const double elapsed = t - start, s = std::min(std::max(elapsed / duration, 0.0), 1.0);
  acceleration = profile == RampProfile::MinimumJerk && elapsed >= 0 && elapsed < duration
                     ? (60 * s - 180 * s * s + 120 * s * s * s) / (duration * duration)
                     : 0.0;  // linear: a step in rate, whose impulse at the ends a PD law absorbs
  return value;
}

}  // namespace mot::io

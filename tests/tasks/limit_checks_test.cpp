// One validation of joint limits for both families (mot/constraints/limit_checks.h): a limit of the wrong
// size, NaN, inverted or negative is refused by the constraint, naming the coordinate; ±∞ means none.
#include <gtest/gtest.h>

#include "common/test_utils.h"
#include "tasks/stack_helpers.h"
#include "mot/constraints/acceleration/joint_limits.h"
#include "mot/constraints/acceleration/torque_limits.h"
#include "mot/constraints/velocity/torque_limits.h"
#include "mot/constraints/velocity/joint_limits.h"
#include "mot/common/math.h"
#include "mot/constraints/velocity/velocity_limits.h"

using namespace mot;
using Eigen::VectorXd;
using mot::testing::expectInvalidArgument;

namespace {

// Every position-limit setter refuses the same inputs with the same words.
template <class Limits>
void expectPositionLimitsChecked(Limits& limits, const model::ModelInterface& m, const std::string& who) {
  const int knee = m.jointIndexQ("LKneeSag");
  VectorXd lo = m.qMin(), hi = m.qMax();
  limits.setLimits(lo, hi);  // the model's own: accepted
  VectorXd free_lo = lo, free_hi = hi;
  free_lo[knee] = -kInf;
  free_hi[knee] = kInf;
  limits.setLimits(free_lo, free_hi);  // ±∞: unlimited
  expectInvalidArgument([&] { limits.setLimits(lo.head(5), hi); }, who + ": position limits must have size nq = " + std::to_string(m.nq()));
  VectorXd nan = hi;
  nan[knee] = std::numeric_limits<double>::quiet_NaN();
  expectInvalidArgument([&] { limits.setLimits(lo, nan); }, who + ": the position limits of 'LKneeSag' must be ordered and not NaN");
  VectorXd inverted_lo = lo;
  inverted_lo[knee] = hi[knee] + 0.1;
  expectInvalidArgument([&] { limits.setLimits(inverted_lo, hi); }, "'LKneeSag' must be ordered");
  // The floating base's entries are not limits: anything there is ignored.
  VectorXd base = lo;
  base[0] = std::numeric_limits<double>::quiet_NaN();
  limits.setLimits(base, hi);
}

}  // namespace

TEST(LimitChecks, PositionLimitsOfBothFamiliesAreCheckedTheSameWay) {
  auto m = mot::testing::coman();
  constraints::velocity::JointLimits velocity(m, 1e-3, 1.0, "vlimits");
  expectPositionLimitsChecked(velocity, *m, "JointLimits 'vlimits'");
  constraints::acceleration::JointLimits acceleration(m, 1e-3, 20.0, "alimits");
  expectPositionLimitsChecked(acceleration, *m, "acceleration::JointLimits 'alimits'");
}

TEST(LimitChecks, MagnitudeLimitsRefuseNanAndNegativeByCoordinate) {
  auto m = mot::testing::coman();
  const int knee = m->jointIndexV("LKneeSag");
  constraints::velocity::VelocityLimits vmax(m, 1.0, "vmax");
  VectorXd v = m->vMax();
  v[knee] = std::numeric_limits<double>::quiet_NaN();
  expectInvalidArgument([&] { vmax.setLimits(v); }, "VelocityLimits 'vmax': the velocity limit of 'LKneeSag' must be >= 0");
  v[knee] = -1.0;
  expectInvalidArgument([&] { vmax.setLimits(v); }, "got -1");
  expectInvalidArgument([&] { vmax.setLimits(v.head(3)); }, "velocity limits must have size nv");
  v[knee] = 0.0;  // a joint held still
  vmax.setLimits(v);
  EXPECT_EQ(vmax.limits()[knee], 0.0);

  constraints::velocity::JointLimits limits(m, 1e-3, 1.0, "limits");
  VectorXd a = VectorXd::Constant(m->nv(), 20.0);
  a[knee] = 0.0;
  expectInvalidArgument([&] { limits.setAccelerationLimits(a); }, "JointLimits 'limits': the acceleration limit of 'LKneeSag' must be > 0");
  a[knee] = std::numeric_limits<double>::quiet_NaN();
  expectInvalidArgument([&] { limits.setAccelerationLimits(a); }, "'LKneeSag' must be > 0");
  a[knee] = kInf;  // none
  a[0] = 0.0;      // the floating base's entry: ignored
  limits.setAccelerationLimits(a);
  expectInvalidArgument([&] { limits.setAccelerationLimits(-1.0); }, "must be > 0");
}

// Both families' TorqueLimits::setLimits: one check (> 0 per actuated joint, NaN refused by name, +∞ for none,
// the floating base's entries ignored).
TEST(LimitChecks, TorqueLimitsOfBothFamiliesAreCheckedTheSameWay) {
  auto m = mot::testing::coman();
  const int knee = m->jointIndexV("LKneeSag");
  constraints::velocity::TorqueLimits velocity(m, 1e-3, 1.0, {}, "vtau");
  constraints::acceleration::TorqueLimits acceleration(m, 1.0, "atau");
  auto expectChecked = [&](auto& limits, const std::string& who) {
    VectorXd tau = m->effortMax();
    tau.head(6).setZero();  // the floating base's: ignored
    tau[knee] = kInf;       // none
    limits.setLimits(tau);
    tau[knee] = std::numeric_limits<double>::quiet_NaN();
    expectInvalidArgument([&] { limits.setLimits(tau); }, who + ": the torque limit of 'LKneeSag' must be > 0");
    tau[knee] = 0.0;
    expectInvalidArgument([&] { limits.setLimits(tau); }, "got 0");
    expectInvalidArgument([&] { limits.setLimits(tau.head(3)); }, who + ": the torque limits must have size nv");
  };
  expectChecked(velocity, "velocity::TorqueLimits 'vtau'");
  expectChecked(acceleration, "acceleration::TorqueLimits 'atau'");
}

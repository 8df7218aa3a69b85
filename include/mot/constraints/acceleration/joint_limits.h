#pragma once
// acceleration::JointLimits: joint position limits as bounds on q̈ for one control period, viable: the joint
// can always still stop before its limit when it brakes at a_max (Del Prete, "Joint position and velocity
// bounds in discrete-time acceleration/torque control", RA-L 2018).
//
// With q̈ = u held over the period dt:  v⁺ = v + u·dt,  q⁺ = q + v·dt + ½ u·dt². Upper side, per joint:
//
//     position:   q⁺ ≤ q_max                  ⇔  u ≤ 2 (q_max − q − v·dt) / dt²
//                 q + v⁺·dt ≤ q_max           ⇔  u ≤ (q_max − q − v·dt) / dt²   (the tighter while q + v·dt ≤ q_max:
//                                                the joint arrives with v⁺ = 0 instead of leaving at +v and
//                                                returning at −v every period; a semi-implicit Euler step's q⁺)
//     viability:  v⁺ ≤ sqrt(2 a_max (q_max − q⁺))
//                 ⇔  dt² u² + dt (2v + a_max·dt) u + v² − 2 a_max (q_max − q − v·dt) ≤ 0  (when v⁺ ≥ 0)
//                 ⇔  u ≤ (−b + sqrt(b² − 4ac)) / (2a),  a = dt², b = dt (2v + a_max·dt), c = v² − 2 a_max (q_max − q − v·dt)
//
// and symmetrically at q_min (rad/s², m/s²; q, v the model's, i.e. the measured state). From a viable state
// braking at a_max stays viable, so the bounds are never tighter than −a_max on the braking side. A state
// that is not viable (measured past a limit, or too fast to stop) is braked at a_max, not within one cycle
// (the bound on that side is −a_max), until it moves back inward at a_max·dt or faster; then it may only not
// accelerate outward (the bound is 0): a recovery that neither kicks the joint nor fights a return already
// under way (a finger bouncing off MuJoCo's soft joint limit). The interval is kept non-empty. Floating-base
// coordinates are unbounded. Bounds on the block qddot (mot/common/blocks.h). No allocation in update().
// The guarantee is for the accelerations commanded: measured on a torque-controlled Panda in MuJoCo
// (tests/sim/acceleration_limits_sim_test.cpp), joint 4 driven at its limit stops 0.7 mrad past it; when
// the simulated motors add a reflected inertia (armature 0.01 kg m²) that the control model lacks, the
// joint brakes about 8 % less than commanded and stops 18 mrad past. Give the model the motors' inertia, or
// a_max below what the joint truly has.
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::acceleration {

class JointLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<JointLimits>;

  /// dt > 0 (s); a_max > 0 (rad/s², every joint). Throws std::invalid_argument otherwise.
  JointLimits(model::ModelRef model, double dt, double a_max, std::string name = "JointLimits");
  /// a_max per velocity coordinate (size nv; the floating base's entries ignored).
  JointLimits(model::ModelRef model, double dt, const Eigen::Ref<const Eigen::VectorXd>& a_max,
              std::string name = "JointLimits");
  const Eigen::VectorXd& accelerationLimits() const { return a_max_; }
  /// Custom limits (size nq, q_min ≤ q_max; the floating base's entries ignored), e.g. a margin inside the
  /// URDF's: a simulator's or a robot's own soft limit then stays untouched. Default: the model's.
  void setLimits(const Eigen::Ref<const Eigen::VectorXd>& q_min, const Eigen::Ref<const Eigen::VectorXd>& q_max);
  const Eigen::VectorXd& lowerLimits() const { return q_min_; }
  const Eigen::VectorXd& upperLimits() const { return q_max_; }

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  double dt_;
  int first_;
  Eigen::VectorXd a_max_, q_min_, q_max_;
};

}  // namespace mot::constraints::acceleration

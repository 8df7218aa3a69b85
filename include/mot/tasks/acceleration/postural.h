#pragma once
// acceleration::Postural: the configuration towards a reference posture, at acceleration level.
//
//     A = I  (nv x nv, Coordinates::All)   or   [0 I]  ((nv − 6) x nv, Coordinates::Joints)
//     b = a_ref + K_d (v_ref − v) + K_p · difference(q_ref, q)      rad/s², m/s²
//
// difference(q_ref, q): the velocity that takes q to q_ref in one second on the configuration manifold
// (the floating base's angular rows in the base frame, like v). v is the model's velocity (set it: the
// measured one). Gains: mot/tasks/acceleration/acceleration_task.h (default K_p = 100/s², K_d = 20/s).
// The reference starts at the model's q, still.
#include "mot/tasks/acceleration/acceleration_task.h"

namespace mot::tasks::acceleration {

class Postural : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<Postural>;
  enum class Coordinates { All, Joints };

  explicit Postural(model::ModelRef model, std::string name = "postural",
                    Coordinates coordinates = Coordinates::Joints);

  /// q_ref (nq), held still. Throws on a wrong size or NaN.
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref);
  /// ... moving at v_ref with acceleration a_ref (both nv).
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref,
                    const Eigen::Ref<const Eigen::VectorXd>& a_ref);
  const Eigen::VectorXd& reference() const { return q_ref_; }
  /// difference(q_ref, q) of the task's rows at the last update.
  const Eigen::VectorXd& error() const { return error_; }
  /// Introspection (Task): the error.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }

 protected:
  void computeAB() override;

 private:
  Eigen::VectorXd q_ref_, v_ref_, a_ref_, difference_, error_;
};

}  // namespace mot::tasks::acceleration

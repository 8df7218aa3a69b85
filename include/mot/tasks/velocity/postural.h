#pragma once
// Postural: the whole configuration towards a reference posture.
//
//     A = I                              nv x nv
//     b = v_ref + λ · difference(q_ref, q)     (rad/s, m/s; λ in 1/s)
//
// difference(q_ref, q) is the velocity that takes q to q_ref in one second on the configuration manifold
// (ModelInterface::difference), so the floating base (position, quaternion) is handled correctly: its
// angular rows are in the base frame like v. On a floating base the 6 base rows are included; use
// setActiveJointsMask or `% Rows{…}` to leave the base free.
// The reference starts at the current q: set the model's state before constructing the task.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Postural : public Task {
 public:
  using Ptr = std::shared_ptr<Postural>;

  explicit Postural(const model::ModelInterface& model, std::string name = "postural");

  /// q_ref of size nq (throws std::invalid_argument otherwise).
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref);
  /// ... and a feed-forward velocity (size nv).
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref);
  const Eigen::VectorXd& reference() const { return q_ref_; }
  const Eigen::VectorXd& referenceVelocity() const { return v_ref_; }
  /// difference(q_ref, q) at the last update.
  const Eigen::VectorXd& error() const { return error_; }

 protected:
  void computeAB() override;

 private:
  const model::ModelInterface& model_;
  Eigen::VectorXd q_ref_, v_ref_, error_;
};

}  // namespace mot::tasks::velocity

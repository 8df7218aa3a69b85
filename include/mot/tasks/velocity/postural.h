#pragma once
// Postural: the whole configuration towards a reference posture.
//
//     A = I                              nv x nv                 (Coordinates::All, the default)
//     b = v_ref + λ · difference(q_ref, q)     (rad/s, m/s; λ in 1/s)
//     A = [0 I], b = its joint rows      (nv − 6) x nv           (Coordinates::Joints, floating base)
//
// difference(q_ref, q) is the velocity that takes q to q_ref in one second on the configuration manifold
// (ModelInterface::difference), so the floating base (position, quaternion) is handled correctly: its
// angular rows are in the base frame like v.
// On a floating base, All also pulls the base to its reference pose (6 rows), Joints leaves it free. All is
// the default because it is OpenSoT's Postural and the founding paper's: its squat (examples/squat_paper.yaml)
// and figures are that task; at the bottom of a stack it also keeps the base from drifting in the null space
// of the levels above. Choose Joints (YAML `coordinates: joints`) for a posture of the joints alone. On a
// fixed base both are the same task.
// The reference starts at the current q: set the model's state before constructing the task.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Postural : public Task {
 public:
  using Ptr = std::shared_ptr<Postural>;

  enum class Coordinates { All, Joints };
  explicit Postural(model::ModelRef model, std::string name = "postural",
                    Coordinates coordinates = Coordinates::All);
  Coordinates coordinates() const { return coordinates_; }

  /// q_ref of size nq (throws std::invalid_argument otherwise), held still: the feed-forward velocity becomes 0.
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref);
  /// ... and a feed-forward velocity (size nv).
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref);
  const Eigen::VectorXd& reference() const { return q_ref_; }
  const Eigen::VectorXd& referenceVelocity() const { return v_ref_; }
  /// difference(q_ref, q) at the last update, the task's rows (nv, or the joints' nv − 6).
  const Eigen::VectorXd& error() const { return error_; }
  /// Introspection (Task): the error.
  Eigen::Ref<const Eigen::VectorXd> trackingError() const override { return error_; }
  /// The posture tracked at the last update: reference() moved by a derived task's displacement
  /// (JointAdmittance's), else reference() itself.
  const Eigen::VectorXd& commandedReference() const { return q_commanded_; }

 protected:
  void computeAB() override;
  /// For derived tasks that move the reference (JointAdmittance), before Postural::computeAB(): the task
  /// then tracks q_ref ⊕ δ (integrate(q_ref, δ, 1)) with feed-forward v_ref + δ̇. Sizes nv (unchecked).
  void setReferenceDisplacement(const Eigen::Ref<const Eigen::VectorXd>& delta,
                                const Eigen::Ref<const Eigen::VectorXd>& rate);
  const model::ModelInterface& model() const { return model_; }

 private:
  const model::ModelInterface& model_;
  Coordinates coordinates_;
  Eigen::VectorXd q_ref_, v_ref_, difference_, error_;  // difference_: nv, error_: its task rows
  Eigen::VectorXd delta_, delta_rate_, q_commanded_;    // nv, nv, nq
  bool displaced_ = false;
};

}  // namespace mot::tasks::velocity

#pragma once
// Momentum: three rows of the robot's centroidal momentum h_G = A_G v = [P ; L] (world-aligned), one task
// for both parts:
//
//     Linear:   A = A_G,lin (= m J_com)   b = P_ref   kg m/s
//     Angular:  A = A_G,ang               b = L_ref   kg m²/s, about the CoM (0: the usual balance regulariser)
//
// h_G is linear in v, so the task is exact (no gain). LinearMomentum and AngularMomentum (their own headers)
// are its two parts by name.
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::tasks::velocity {

class Momentum : public Task {
 public:
  using Ptr = std::shared_ptr<Momentum>;
  enum class Part { Linear, Angular };

  Momentum(model::ModelRef model, Part part, std::string name);
  Part part() const { return part_; }

  /// P_ref or L_ref (world axes). Finite, or throws std::invalid_argument naming the task.
  void setReference(const Eigen::Vector3d& reference);
  const Eigen::Vector3d& reference() const { return reference_; }
  /// "x", "y", "z": the world axis of the row.
  std::string rowLabel(int row) const override;

 protected:
  void computeAB() override;

 private:
  const model::ModelInterface& model_;
  Part part_;
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();
  Eigen::MatrixXd AG_;  // 6 x nv
};

}  // namespace mot::tasks::velocity

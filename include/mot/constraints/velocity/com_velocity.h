#pragma once
// CoMVelocity: bound on the velocity of the centre of mass.
//
//     −ċ_max ≤ J_com v ≤ ċ_max        3 rows, world frame, m/s
#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class CoMVelocity : public Constraint {
 public:
  using Ptr = std::shared_ptr<CoMVelocity>;

  CoMVelocity(model::ModelRef model, const Eigen::Vector3d& velocity_max, std::string name = "com_velocity");
  void setLimits(const Eigen::Vector3d& velocity_max);

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  Eigen::Vector3d max_;
};

}  // namespace mot::constraints::velocity

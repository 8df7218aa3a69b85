#pragma once
// CartesianPosition: keep a point (a link's origin, or the CoM) on one side of given planes.
//
//     N p ≤ d                          planes: N (k x 3) outward normals, d (k), in the world or base frame (m)
//     N J_p v ≤ γ (d − N p)/dt         first-order prediction p(t+dt) ≈ p + J_p v dt;  dt in s, 0 < γ ≤ 1
//
// J_p: the linear rows of the link's Jacobian (world-aligned, or relative to a base link), or J_com.
#include <string_view>

#include "mot/constraints/constraint.h"
#include "mot/model/model_interface.h"

namespace mot::constraints::velocity {

class CartesianPosition : public Constraint {
 public:
  using Ptr = std::shared_ptr<CartesianPosition>;
  /// Tag selecting the CoM instead of a link.
  struct CoM {};

  /// `name`: empty for the link's name.
  CartesianPosition(model::ModelRef model, std::string_view link, const Eigen::Ref<const Eigen::MatrixXd>& N,
                    const Eigen::Ref<const Eigen::VectorXd>& d, double dt, std::string_view base_link = "world",
                    double gain = 1.0, std::string name = "");
  CartesianPosition(model::ModelRef model, CoM, const Eigen::Ref<const Eigen::MatrixXd>& N,
                    const Eigen::Ref<const Eigen::VectorXd>& d, double dt, double gain = 1.0,
                    std::string name = "com_position");

  /// Same k as at construction.
  void setPlanes(const Eigen::Ref<const Eigen::MatrixXd>& N, const Eigen::Ref<const Eigen::VectorXd>& d);

 protected:
  void computeConstraint() override;

 private:
  const model::ModelInterface& model_;
  bool com_ = false;
  int link_ = -1, base_ = -1;
  double dt_, gain_;
  Eigen::MatrixXd N_, J_, Jp_;
  Eigen::VectorXd d_;
};

}  // namespace mot::constraints::velocity

#pragma once
// force::FrictionCones: each contact force inside its linearised friction cone, in the contact's own frame
// (the link frame, normal = z; or, after setWorldNormal, a frame whose z is a fixed world direction: the
// ground's normal under point feet whose frames turn with the leg), and its normal force above a minimum.
// With f = R_iᵀ f_i (local force):
//
//     |f_x| ≤ μ' f_z,   |f_y| ≤ μ' f_z,   f_z ≥ f_min          (5 rows per contact, N)
//
// Linearisations of the cone |f_t| ≤ μ f_z (μ per contact):
//   Inscribed (default): μ' = μ/√2, the largest pyramid inside the cone: every force it admits is in the
//                        cone (conservative: it cuts the cone's diagonals).
//   PerAxis:             μ' = μ, the pyramid that contains the cone: each tangential axis reaches μ f_z
//                        (the founding paper's figures use this one), but |f_t| may reach √2 μ f_z on a diagonal.
#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"

namespace mot::constraints::force {

enum class ConeLinearization { Inscribed, PerAxis };

class FrictionCones : public Constraint {
 public:
  using Ptr = std::shared_ptr<FrictionCones>;

  /// One μ (> 0) for every contact.
  FrictionCones(mot::force::ContactsRef contacts, double mu, ConeLinearization linearization = ConeLinearization::Inscribed,
                double min_normal_force = 0.0, std::string name = "friction_cones");
  /// One μ per contact.
  FrictionCones(mot::force::ContactsRef contacts, const Eigen::Ref<const Eigen::VectorXd>& mu,
                ConeLinearization linearization = ConeLinearization::Inscribed, double min_normal_force = 0.0,
                std::string name = "friction_cones");

  void setFrictionCoefficient(const Eigen::Ref<const Eigen::VectorXd>& mu);
  const Eigen::VectorXd& frictionCoefficient() const { return mu_; }
  /// The coefficient μ' each pyramid face uses.
  double pyramidCoefficient(int contact) const;
  void setMinimumNormalForce(double f_min);
  /// Every cone about this world direction (normalised; not zero, finite) instead of its link's z axis.
  void setWorldNormal(const Eigen::Vector3d& normal);
  ConeLinearization linearization() const { return linearization_; }
  /// "<name>[<link>].<face>", e.g. "friction_cones[l_sole].fx+".
  std::string rowName(int row) const override;

 protected:
  void computeConstraint() override;

 private:
  const mot::force::Contacts& contacts_;
  Eigen::VectorXd mu_;
  ConeLinearization linearization_;
  double min_normal_force_;
  bool world_normal_ = false;
  Eigen::Matrix3d world_R_ = Eigen::Matrix3d::Identity();  // its z: the world normal
};

}  // namespace mot::constraints::force

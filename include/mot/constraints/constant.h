#pragma once
// Constant constraint: user-given bounds lower ≤ x ≤ upper and/or rows lA ≤ A x ≤ uA, for tests and for
// constraints computed outside MoT. Setters store; the data takes effect at the next update().
#include "mot/constraints/constraint.h"

namespace mot::constraints {

class Constant : public Constraint {
 public:
  using Ptr = std::shared_ptr<Constant>;

  /// Bounds only: lower ≤ x ≤ upper (size n each).
  Constant(std::string name, const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper);
  /// General rows only: lA ≤ A x ≤ uA.
  Constant(std::string name, const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lA,
           const Eigen::Ref<const Eigen::VectorXd>& uA);

  void setBounds(const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper);
  void setRows(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lA,
               const Eigen::Ref<const Eigen::VectorXd>& uA);

 protected:
  void computeConstraint() override;

 private:
  Eigen::MatrixXd A_value_;
  Eigen::VectorXd lA_value_, uA_value_, lower_value_, upper_value_;
};

}  // namespace mot::constraints

#include "mot/constraints/constant.h"

#include <stdexcept>

namespace mot::constraints {

Constant::Constant(std::string name, const Eigen::Ref<const Eigen::VectorXd>& lower,
                   const Eigen::Ref<const Eigen::VectorXd>& upper)
    : Constraint(std::move(name), static_cast<int>(lower.size()), 0, true) {
  setBounds(lower, upper);
  lower_ = lower_value_;
  upper_ = upper_value_;
}

Constant::Constant(std::string name, const Eigen::Ref<const Eigen::MatrixXd>& A,
                   const Eigen::Ref<const Eigen::VectorXd>& lA, const Eigen::Ref<const Eigen::VectorXd>& uA)
    : Constraint(std::move(name), static_cast<int>(A.cols()), static_cast<int>(A.rows()), false) {
  setRows(A, lA, uA);
  A_ = A_value_;
  lA_ = lA_value_;
  uA_ = uA_value_;
}

void Constant::setBounds(const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper) {
  if (!hasBounds() || lower.size() != n() || upper.size() != n())
    throw std::invalid_argument("constant constraint '" + name() + "': bounds must have size " + std::to_string(n()) +
                                " and be given at construction");
  lower_value_ = lower;
  upper_value_ = upper;
}

void Constant::setRows(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lA,
                       const Eigen::Ref<const Eigen::VectorXd>& uA) {
  if (A.rows() != rows() || A.cols() != n() || lA.size() != rows() || uA.size() != rows())
    throw std::invalid_argument("constant constraint '" + name() + "': rows must be " + std::to_string(rows()) +
                                " x " + std::to_string(n()));
  A_value_ = A;
  lA_value_ = lA;
  uA_value_ = uA;
}

void Constant::computeConstraint() {
  if (hasBounds()) {
    lower_ = lower_value_;
    upper_ = upper_value_;
  }
  if (rows() > 0) {
    A_ = A_value_;
    lA_ = lA_value_;
    uA_ = uA_value_;
  }
}

}  // namespace mot::constraints

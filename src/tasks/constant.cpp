#include "mot/tasks/constant.h"

#include <stdexcept>

namespace mot::tasks {

Constant::Constant(std::string name, const Eigen::Ref<const Eigen::MatrixXd>& A,
                   const Eigen::Ref<const Eigen::VectorXd>& b, const Eigen::Ref<const Eigen::VectorXd>& c)
    : Task(std::move(name), static_cast<int>(A.rows()), static_cast<int>(A.cols()), c.size() > 0) {
  A_value_ = A;
  setB(b);
  if (c.size() > 0) setC(c);
  A_ = A_value_;
  b_ = b_value_;
  c_ = c_value_;
}

void Constant::setA(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  if (A.rows() != A_value_.rows() || A.cols() != A_value_.cols())
    throw std::invalid_argument("Constant task '" + name() + "': A must be " + std::to_string(A_value_.rows()) + " x " +
                                std::to_string(A_value_.cols()));
  A_value_ = A;
}

void Constant::setB(const Eigen::Ref<const Eigen::VectorXd>& b) {
  if (b.size() != A_value_.rows())
    throw std::invalid_argument("Constant task '" + name() + "': b must have size " + std::to_string(A_value_.rows()));
  b_value_ = b;
}

void Constant::setC(const Eigen::Ref<const Eigen::VectorXd>& c) {
  if (c.size() != A_value_.cols() || !hasLinearTerm())
    throw std::invalid_argument("Constant task '" + name() + "': c must have size " + std::to_string(A_value_.cols()) +
                                " and be given at construction");
  c_value_ = c;
}

void Constant::computeAB() {
  A_ = A_value_;
  b_ = b_value_;
  if (c_.size() > 0) c_ = c_value_;
}

}  // namespace mot::tasks

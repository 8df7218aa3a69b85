#pragma once
// Constant: a task with user-given data, for tests and for users' own objectives computed elsewhere:
//
//     cost(x) = ½ ‖A x − b‖²_W (+ cᵀx)     A, b (and c) set by the user; sizes fixed at construction.
//
// The setters store the data; it takes effect at the next update() (like every task, A and b change only there).
#include "mot/tasks/task.h"

namespace mot::tasks {

class Constant : public Task {
 public:
  using Ptr = std::shared_ptr<Constant>;

  /// c empty = no linear term. Throws std::invalid_argument on size mismatch.
  Constant(std::string name, const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
           const Eigen::Ref<const Eigen::VectorXd>& c = Eigen::VectorXd());

  /// Same sizes as at construction (throws otherwise).
  void setA(const Eigen::Ref<const Eigen::MatrixXd>& A);
  void setB(const Eigen::Ref<const Eigen::VectorXd>& b);
  void setC(const Eigen::Ref<const Eigen::VectorXd>& c);

 protected:
  void computeAB() override;

 private:
  Eigen::MatrixXd A_value_;
  Eigen::VectorXd b_value_, c_value_;
};

}  // namespace mot::tasks

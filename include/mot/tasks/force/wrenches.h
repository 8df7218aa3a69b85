#pragma once
// force::Wrenches: track (or minimise) every contact wrench at once (x = the stacked contact wrenches).
//
//     A = I (n x n)      b = [w_1,ref ; … ; w_k,ref]   (world frame; 0 by default)
//
// With zero references and a small weight this is the usual regularisation of a force distribution
// (the minimum-norm wrenches among those that realise the task above it): see also Regularization.
#include "mot/force/contacts.h"
#include "mot/tasks/task.h"

namespace mot::tasks::force {

class Wrenches : public Task {
 public:
  using Ptr = std::shared_ptr<Wrenches>;

  explicit Wrenches(mot::force::ContactsRef contacts, std::string name = "wrenches");

  /// All references stacked (size n).
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& wrenches);
  /// The reference of one contact (size 6 or 3).
  void setReference(std::string_view link, const Eigen::Ref<const Eigen::VectorXd>& wrench);
  const Eigen::VectorXd& reference() const { return reference_; }

 protected:
  void computeAB() override;

 private:
  const mot::force::Contacts& contacts_;
  Eigen::VectorXd reference_;
};

/// force::Regularization: ½‖x‖², the minimum-norm wrenches (Wrenches with zero references), weight 1e-3
/// by default so that it only breaks ties.
class Regularization : public Wrenches {
 public:
  explicit Regularization(mot::force::ContactsRef contacts, double weight = 1e-3,
                          std::string name = "wrench_regularization");
};

}  // namespace mot::tasks::force

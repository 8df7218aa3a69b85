#pragma once
// force::Wrench: track (or minimise) the wrench of one contact (x = the stacked contact wrenches).
//
//     A = [0 … I … 0]  (the contact's 6 or 3 columns)      b = w_ref  (world frame: [f (N) ; τ (N m)])
//
// With w_ref = 0 (the default) the task minimises that contact's wrench.
#include "mot/force/contacts.h"
#include "mot/tasks/task.h"

namespace mot::tasks::force {

class Wrench : public Task {
 public:
  using Ptr = std::shared_ptr<Wrench>;

  /// `link` must be one of the contacts (throws otherwise).
  Wrench(mot::force::ContactsRef contacts, std::string_view link, std::string name = "");

  /// Size 6 (surface) or 3 (point), world frame.
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& wrench);
  const Eigen::VectorXd& reference() const { return reference_; }

 protected:
  void computeAB() override;

 private:
  int offset_ = 0;
  Eigen::VectorXd reference_;
};

}  // namespace mot::tasks::force

#pragma once
// force::WrenchLimits: bounds on every contact wrench, world frame.
//
//     lower_i ≤ w_i ≤ upper_i      w_i = [f_i (N) ; τ_i (N m)] (or f_i for point contacts)
#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"

namespace mot::constraints::force {

class WrenchLimits : public Constraint {
 public:
  using Ptr = std::shared_ptr<WrenchLimits>;

  /// −limit ≤ every component ≤ limit (limit > 0).
  WrenchLimits(mot::force::ContactsRef contacts, double limit, std::string name = "wrench_limits");
  /// The same bounds (size 6 or 3) for every contact.
  WrenchLimits(mot::force::ContactsRef contacts, const Eigen::Ref<const Eigen::VectorXd>& lower,
               const Eigen::Ref<const Eigen::VectorXd>& upper, std::string name = "wrench_limits");

  /// Bounds of one contact (size 6 or 3; lower ≤ upper).
  void setLimits(std::string_view link, const Eigen::Ref<const Eigen::VectorXd>& lower,
                 const Eigen::Ref<const Eigen::VectorXd>& upper);

 protected:
  void computeConstraint() override;

 private:
  const mot::force::Contacts& contacts_;
  Eigen::VectorXd lower_limits_, upper_limits_;  // size n
};

}  // namespace mot::constraints::force

#pragma once
// acceleration::Contact: a link that stays in contact, at acceleration level.
//
//     A = J                         6 x nv (surface contact) or its 3 linear rows (point contact), world-aligned
//     b = −J̇ v − K_d J v            m/s², rad/s²
//
// With K_d = 0 (the default) this is J q̈ + J̇ v = 0, the contact's acceleration is zero; K_d > 0 (1/s) also
// damps the contact velocity the controller measures (drift, an impact). Use it as a task at the top of a
// stack or as a constraint (`constraints::TaskToConstraint`). K_p is not used: a contact has no pose target.
#include <string_view>

#include "mot/force/contacts.h"
#include "mot/tasks/acceleration/acceleration_task.h"

namespace mot::tasks::acceleration {

class Contact : public AccelerationTask {
 public:
  using Ptr = std::shared_ptr<Contact>;

  /// Unknown links throw with the closest names.
  Contact(model::ModelRef model, std::string_view link,
          force::ContactType type = force::ContactType::Surface, std::string name = "");
  int link() const { return link_; }

 protected:
  void computeAB() override;

 private:
  int link_;
  Eigen::MatrixXd J_;  // 6 x nv
  model::Vector6d twist_, jdot_v_;
};

}  // namespace mot::tasks::acceleration

#include "mot/tasks/acceleration/contact.h"

namespace mot::tasks::acceleration {

Contact::Contact(model::ModelRef model, std::string_view link, force::ContactType type, std::string name)
    : AccelerationTask(name.empty() ? "contact_" + std::string(link) : std::move(name),
                       type == force::ContactType::Surface ? 6 : 3, model, 0.0),
      link_(model->linkId(link)) {
  setGains(0.0, 0.0);
  J_.setZero(6, model->nv());
  twist_.setZero();
  jdot_v_.setZero();
}

void Contact::computeAB() {
  model_.getJacobian(link_, J_);
  model_.getTwist(link_, twist_);
  model_.getJdotTimesV(link_, jdot_v_);
  const int r = rows();
  A_ = J_.topRows(r);
  b_ = -jdot_v_.head(r) - kd_ * twist_.head(r);
}

}  // namespace mot::tasks::acceleration

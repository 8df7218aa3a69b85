#include "mot/constraints/force/normal_torque.h"

#include <limits>
#include <stdexcept>

namespace mot::constraints::force {

NormalTorque::NormalTorque(mot::force::ContactsRef contacts, double half_length_x, double half_length_y, double mu,
                           std::string name)
    : Constraint(std::move(name), contacts->n(), 8 * contacts->size(), false),
      contacts_(contacts),
      X_(half_length_x),
      Y_(half_length_y),
      mu_(mu) {
  keepAlive(contacts.ptr());
  setBlocks(contacts->blocks());
  if (contacts->type() != mot::force::ContactType::Surface)
    throw std::invalid_argument("force::NormalTorque '" + this->name() + "': needs surface contacts");
  if (!(X_ > 0) || !(Y_ > 0) || !(mu_ > 0))
    throw std::invalid_argument("force::NormalTorque '" + this->name() + "': X, Y and mu must be > 0");
}

void NormalTorque::computeConstraint() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Eigen::Isometry3d T;
  Eigen::Matrix<double, 6, 1> local;
  const double m = mu_ * (X_ + Y_);
  for (int i = 0; i < contacts_.size(); ++i) {
    contacts_.pose(i, T);
    int row = 8 * i;
    for (double s1 : {-1.0, 1.0}) {
      for (double s2 : {-1.0, 1.0}) {
        // τ_z ≥ τ_min:  −τ_z − μ(X+Y) f_z + s1 (Y f_x − μ τ_x) + s2 (X f_y − μ τ_y) ≤ 0
        local << s1 * Y_, s2 * X_, -m, -s1 * mu_, -s2 * mu_, -1;
        contacts_.localRow(i, T.linear(), local, A_.row(row));
        lA_[row] = -inf;
        uA_[row++] = 0;
        // τ_z ≤ τ_max:  τ_z − μ(X+Y) f_z + s1 (Y f_x + μ τ_x) + s2 (X f_y + μ τ_y) ≤ 0
        local << s1 * Y_, s2 * X_, -m, s1 * mu_, s2 * mu_, 1;
        contacts_.localRow(i, T.linear(), local, A_.row(row));
        lA_[row] = -inf;
        uA_[row++] = 0;
      }
    }
  }
}

}  // namespace mot::constraints::force

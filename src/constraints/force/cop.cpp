#include "mot/constraints/force/cop.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mot::constraints::force {

CoP::CoP(mot::force::ContactsRef contacts, const Rectangle& rectangle, std::string name)
    : Constraint(std::move(name), contacts->n(), 4 * contacts->size(), false), contacts_(contacts) {
  keepAlive(contacts.ptr());
  setBlocks(contacts->blocks());
  if (contacts->type() != mot::force::ContactType::Surface)
    throw std::invalid_argument("force::CoP '" + this->name() + "': needs surface contacts (force and torque)");
  rectangles_.assign(static_cast<std::size_t>(contacts->size()), rectangle);
  for (int i = 0; i < contacts->size(); ++i) setRectangle(contacts->linkName(i), rectangle);
}

void CoP::setRectangle(std::string_view link, const Rectangle& r) {
  if (!(r.x_min <= r.x_max) || !(r.y_min <= r.y_max) || !std::isfinite(r.x_min) || !std::isfinite(r.x_max) ||
      !std::isfinite(r.y_min) || !std::isfinite(r.y_max))
    throw std::invalid_argument("force::CoP '" + name() + "': the rectangle of '" + std::string(link) +
                                "' must be finite with x_min <= x_max, y_min <= y_max");
  rectangles_[static_cast<std::size_t>(contacts_.index(link))] = r;
}

void CoP::computeConstraint() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Eigen::Isometry3d T;
  Eigen::Matrix<double, 6, 1> local;
  for (int i = 0; i < contacts_.size(); ++i) {
    contacts_.pose(i, T);
    const Rectangle& r = rectangles_[static_cast<std::size_t>(i)];
    // local wrench [f_x f_y f_z τ_x τ_y τ_z]: rows ≤ 0
    const double rows[4][6] = {{0, 0, -r.x_max, 0, -1, 0},   // −τ_y − x_max f_z ≤ 0
                               {0, 0, r.x_min, 0, 1, 0},     // x_min f_z + τ_y ≤ 0
                               {0, 0, -r.y_max, 1, 0, 0},    // τ_x − y_max f_z ≤ 0
                               {0, 0, r.y_min, -1, 0, 0}};   // y_min f_z − τ_x ≤ 0
    for (int k = 0; k < 4; ++k) {
      local = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(rows[k]);
      contacts_.localRow(i, T.linear(), local, A_.row(4 * i + k));
      lA_[4 * i + k] = -inf;
      uA_[4 * i + k] = 0;
    }
  }
}

std::string CoP::rowName(int row) const {
  static const char* const kSides[4] = {"x_max", "x_min", "y_max", "y_min"};
  if (row < 0 || row >= rows()) return Constraint::rowName(row);
  return name() + "[" + contacts_.linkName(row / 4) + "]." + kSides[row % 4];
}

}  // namespace mot::constraints::force

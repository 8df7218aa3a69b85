#pragma once
// force::CoP: the centre of pressure of each (surface) contact inside a rectangle of its own frame.
// With the local wrench f = R_iᵀ f_i, τ = R_iᵀ τ_i (about the contact origin), the CoP is
// (−τ_y / f_z, τ_x / f_z), and for f_z ≥ 0 the rectangle [x_min, x_max] × [y_min, y_max] (m) reads
//
//     x_min f_z ≤ −τ_y ≤ x_max f_z,     y_min f_z ≤ τ_x ≤ y_max f_z          (4 rows per contact)
//
// Pair it with FrictionCones (f_z ≥ 0). Surface contacts only.
#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"

namespace mot::constraints::force {

struct Rectangle {
  double x_min, x_max, y_min, y_max;  ///< m, in the contact frame; x_min ≤ x_max, y_min ≤ y_max
};

class CoP : public Constraint {
 public:
  using Ptr = std::shared_ptr<CoP>;

  /// The same rectangle for every contact.
  CoP(mot::force::ContactsRef contacts, const Rectangle& rectangle, std::string name = "cop");
  void setRectangle(std::string_view link, const Rectangle& rectangle);
  const Rectangle& rectangle(int contact) const { return rectangles_[static_cast<std::size_t>(contact)]; }
  /// "<name>[<link>].<face>", e.g. "cop[l_sole].x_max".
  std::string rowName(int row) const override;

 protected:
  void computeConstraint() override;

 private:
  const mot::force::Contacts& contacts_;
  std::vector<Rectangle> rectangles_;
};

}  // namespace mot::constraints::force

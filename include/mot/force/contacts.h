#pragma once
// Contacts: the force variables of a contact problem and where each contact sits in them.
//
//     x = [w_1 ; w_2 ; … ; w_k],   w_i = [f_i ; τ_i]  (surface contact, 6 values)   or   w_i = f_i  (point, 3)
//
// f_i (N) is the force the environment applies on the robot at the origin of contact link i, τ_i (N m) the
// torque about that origin; both in the WORLD frame. Each contact's own frame is its link's frame
// (normal = the link's z axis), read from the model at each update: tasks and constraints rotate into it.
//
// Names are resolved once here; the model is held by reference (the user owns and updates it).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mot/common/blocks.h"
#include "mot/model/model_interface.h"

namespace mot::force {

enum class ContactType {
  Surface,  ///< 6 variables per contact: force and torque
  Point,    ///< 3 variables per contact: force only
};

// Owned by a std::shared_ptr (std::make_shared<Contacts>(model, links)): the force tasks and constraints take it
// as a ContactsRef and share its ownership, as it shares its model's (mot/common/shared_ref.h).
class Contacts {
 public:
  /// Throws std::invalid_argument for an unknown or repeated link, or no links.
  Contacts(model::ModelRef model, std::vector<std::string> links, ContactType type = ContactType::Surface);

  const model::ModelInterface& model() const { return *model_; }
  ContactType type() const { return type_; }
  /// Number of contacts.
  int size() const { return static_cast<int>(links_.size()); }
  /// Variables per contact: 6 (surface) or 3 (point).
  int wrenchSize() const { return type_ == ContactType::Surface ? 6 : 3; }
  /// Number of variables, size() · wrenchSize().
  int n() const { return size() * wrenchSize(); }
  /// First variable of contact i.
  int offset(int i) const { return i * wrenchSize(); }
  const std::string& linkName(int i) const { return links_[static_cast<std::size_t>(i)]; }
  int linkId(int i) const { return link_ids_[static_cast<std::size_t>(i)]; }
  /// The blocks of x these wrenches are ("wrench:<link>", wrenchSize() each, in order): what every force
  /// task and constraint declares (mot/common/blocks.h), so a layout places them.
  Blocks blocks() const;
  /// Contact index of a link name; throws with the closest contact names.
  int index(std::string_view link) const;

  /// World pose of contact i's frame, from the model's last update.
  void pose(int i, Eigen::Isometry3d& world_T_contact) const { model_->getPose(linkId(i), world_T_contact); }

  /// Writes into `row` (size n, zeroed elsewhere) the row that applies `local_row` to contact i's wrench
  /// expressed in its own frame: local_rowᵀ [R_iᵀ f_i ; R_iᵀ τ_i] = rowᵀ x. `local_row` has wrenchSize()
  /// entries (first 3 on the force, last 3 on the torque). `R` is contact i's world rotation.
  void localRow(int i, const Eigen::Matrix3d& R, const Eigen::Ref<const Eigen::VectorXd>& local_row,
                Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const;

  /// Contact i's wrench of x expressed in its own frame: [R_iᵀ f ; R_iᵀ τ] (or R_iᵀ f for points).
  Eigen::VectorXd localWrench(const Eigen::Ref<const Eigen::VectorXd>& x, int i) const;

 private:
  model::ModelRef model_;  // shares the model's ownership
  std::vector<std::string> links_;
  std::vector<int> link_ids_;
  ContactType type_;
};

/// What force tasks and constraints take: Contacts that they share the ownership of, never null.
using ContactsRef = SharedRef<const Contacts>;

}  // namespace mot::force

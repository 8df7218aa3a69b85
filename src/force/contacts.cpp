#include "mot/force/contacts.h"

#include <algorithm>
#include <stdexcept>

#include "mot/common/names.h"

namespace mot::force {

Contacts::Contacts(model::ModelRef model, std::vector<std::string> links, ContactType type)
    : model_(std::move(model)), links_(std::move(links)), type_(type) {
  if (links_.empty()) throw std::invalid_argument("Contacts: no contact link given");
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (std::find(links_.begin(), links_.begin() + static_cast<std::ptrdiff_t>(i), links_[i]) !=
        links_.begin() + static_cast<std::ptrdiff_t>(i))
      throw std::invalid_argument("Contacts: link '" + links_[i] + "' is given twice");
    link_ids_.push_back(model_->linkId(links_[i]));
  }
}

int Contacts::index(std::string_view link) const { return findNameOrThrow(link, links_, "contact"); }

void Contacts::localRow(int i, const Eigen::Matrix3d& R, const Eigen::Ref<const Eigen::VectorXd>& local_row,
                        Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const {
  row.setZero();
  row.segment<3>(offset(i)) = (R * local_row.head<3>()).transpose();
  if (type_ == ContactType::Surface) row.segment<3>(offset(i) + 3) = (R * local_row.segment<3>(3)).transpose();
}

Eigen::VectorXd Contacts::localWrench(const Eigen::Ref<const Eigen::VectorXd>& x, int i) const {
  if (x.size() != n())
    throw std::invalid_argument("Contacts::localWrench: x has size " + std::to_string(x.size()) + ", expected " +
                                std::to_string(n()));
  Eigen::Isometry3d T;
  pose(i, T);
  const Eigen::Matrix3d Rt = T.linear().transpose();
  Eigen::VectorXd w(wrenchSize());
  w.head<3>() = Rt * x.segment<3>(offset(i));
  if (type_ == ContactType::Surface) w.tail<3>() = Rt * x.segment<3>(offset(i) + 3);
  return w;
}

Blocks Contacts::blocks() const {
  Blocks blocks;
  for (const auto& link : links_) blocks.push_back({wrenchBlock(link), wrenchSize()});
  return blocks;
}

}  // namespace mot::force

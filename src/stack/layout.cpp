#include "mot/stack/layout.h"

#include <memory>
#include <stdexcept>

#include "mot/common/names.h"
#include "mot/stack/placed.h"

namespace mot::stack {

Layout::Layout(Blocks blocks) {
  for (auto& b : blocks) add(std::move(b.name), b.size);
}

Layout Layout::velocity(const model::ModelInterface& model) { return Layout({{kVelocityBlock, model.nv()}}); }

Layout Layout::forces(const force::Contacts& contacts) { return Layout(contacts.blocks()); }

Layout Layout::inverseDynamics(const model::ModelInterface& model, const force::Contacts& contacts) {
  if (&contacts.model() != &model)
    throw std::invalid_argument("Layout::inverseDynamics: the contacts are built on another model");
  Layout layout({{kAccelerationBlock, model.nv()}});
  for (auto& b : contacts.blocks()) layout.add(b.name, b.size);
  return layout;
}

Layout& Layout::add(std::string name, int size) {
  if (name.empty()) throw std::invalid_argument("Layout: a block needs a name");
  if (size <= 0) throw std::invalid_argument("Layout: block '" + name + "' needs a positive size, not " + std::to_string(size));
  if (has(name)) throw std::invalid_argument("Layout: block '" + name + "' is named twice");
  offsets_.push_back(n_);
  n_ += size;
  names_.push_back(name);
  blocks_.push_back({std::move(name), size});
  return *this;
}

bool Layout::has(std::string_view name) const {
  for (const auto& b : blocks_)
    if (b.name == name) return true;
  return false;
}

int Layout::index(std::string_view name) const {
  for (std::size_t i = 0; i < blocks_.size(); ++i)
    if (blocks_[i].name == name) return static_cast<int>(i);
  return findNameOrThrow(name, names_, "block of x");
}

std::vector<std::string> Layout::variableNames(const model::ModelInterface* model) const {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(n_));
  for (const auto& b : blocks_) {
    const bool joints = model && b.size == model->nv() && (b.name == kVelocityBlock || b.name == kAccelerationBlock);
    static const char* const kWrench[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
    for (int i = 0; i < b.size; ++i) {
      std::string entry = joints ? model->vNames()[static_cast<std::size_t>(i)]
                          : (b.name.rfind("wrench:", 0) == 0 && b.size <= 6) ? kWrench[i]
                                                                           : std::to_string(i);
      names.push_back(b.name + "[" + entry + "]");
    }
  }
  return names;
}

std::vector<Layout::Segment> Layout::segments(const Blocks& declared, const std::string& owner) const {
  std::vector<Segment> out;
  int local = 0;
  for (std::size_t k = 0; k < declared.size(); ++k) {
    const Block& d = declared[k];
    for (std::size_t j = 0; j < k; ++j)
      if (declared[j].name == d.name) throw std::invalid_argument(owner + ": block '" + d.name + "' is named twice");
    int i = 0;
    try {
      i = index(d.name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(owner + " acts on a block this layout " + describeBlocks(blocks_) +
                                  " lacks: " + e.what());
    }
    const int size = blocks_[static_cast<std::size_t>(i)].size;
    if (size != d.size)
      throw std::invalid_argument(owner + ": block '" + d.name + "' has " + std::to_string(d.size) +
                                  " variables, the layout's " + std::to_string(size));
    const int global = offsets_[static_cast<std::size_t>(i)];
    if (!out.empty() && out.back().local + out.back().size == local && out.back().global + out.back().size == global)
      out.back().size += size;  // adjacent in both: one copy
    else
      out.push_back({local, global, size});
    local += size;
  }
  return out;
}

namespace {

// A node on the whole layout (or on all of x, of the layout's size) is itself; one on some blocks is placed.
template <class Placed, class Ptr>
Ptr placeNode(const Ptr& node, const Layout& layout, const char* what) {
  if (!node) throw std::invalid_argument(std::string("Layout::place: null ") + what);
  if (sameBlocks(node->blocks(), layout.blocks())) return node;
  const auto& b = node->blocks();
  if (b.size() == 1 && b[0].name == kVelocityBlock)
    throw std::invalid_argument(std::string("Layout::place: ") + what + " '" + node->name() +
                                "' is a velocity " + what + " (x = v) and names no block of this layout " +
                                describeBlocks(layout.blocks()) + ": use the same family's type (acceleration::...)");
  if (node->blocks().empty()) {
    if (node->n() == layout.n()) return node;
    throw std::invalid_argument(std::string("Layout::place: ") + what + " '" + node->name() + "' spans all of x with " +
                                std::to_string(node->n()) + " variables and names no blocks; this layout " +
                                describeBlocks(layout.blocks()) + " has " + std::to_string(layout.n()) + " (a velocity " +
                                what + " in an acceleration problem?)");
  }
  return std::make_shared<Placed>(node, layout);
}

}  // namespace

tasks::Task::Ptr Layout::place(const tasks::Task::Ptr& task) const { return placeNode<PlacedTask>(task, *this, "task"); }

constraints::Constraint::Ptr Layout::place(const constraints::Constraint::Ptr& constraint) const {
  return placeNode<PlacedConstraint>(constraint, *this, "constraint");
}

}  // namespace mot::stack

#pragma once
// Layout: a problem's variable x as named blocks, and the placement of tasks and constraints written on some
// of them (TSID's formulation, OpenSoT's AffineHelper):
//
//     inverse dynamics:  x = [ qddot (nv) ; wrench:l_sole (6) ; wrench:r_sole (6) ]
//     velocity IK:       x = [ v (nv) ]                       contact forces:  x = [ wrench:<link> … ]
//
// A task declares the blocks its columns act on (Task::blocks(), mot/common/blocks.h): an acceleration task
// acts on `qddot`, a friction cone on the wrenches, the floating-base dynamics on both. place() returns a
// task of n = layout.n() with the task's columns at its blocks' columns and zeros elsewhere (rows, b, W and
// names unchanged): A_x[:, offset(block)…] = A_task[:, its columns of block]. A task already on the whole
// layout, or one that declares no blocks and has n = layout.n(), is returned as it is (no copy, no cost):
// today's velocity and force problems are one-layout problems and keep their speed.
//
//     const auto x = stack::Layout::inverseDynamics(model, contacts);
//     auto stack = (x(l_contact) + x(r_contact)) / x(com) / x(posture) << x(dynamics) << x(torque_limits);
//
// Errors (std::invalid_argument, at placement): a block the layout lacks (with the closest names), a block
// of another size, a block named twice, a task on all of x of another size.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "mot/common/blocks.h"
#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"
#include "mot/model/model_interface.h"
#include "mot/tasks/task.h"

namespace mot::stack {

class Layout {
 public:
  Layout() = default;
  /// Blocks in column order: names distinct and non-empty, sizes positive (throws otherwise).
  explicit Layout(Blocks blocks);

  /// x = v (nv): velocity IK.
  static Layout velocity(const model::ModelInterface& model);
  /// x = the contacts' wrenches, one block per contact ("wrench:<link>", 6 or 3), in the contacts' order.
  static Layout forces(const force::Contacts& contacts);
  /// x = [qddot (nv) ; the contacts' wrenches]: inverse dynamics.
  static Layout inverseDynamics(const model::ModelInterface& model, const force::Contacts& contacts);

  /// Appends a block (checked as in the constructor).
  Layout& add(std::string name, int size);

  int n() const { return n_; }
  const Blocks& blocks() const { return blocks_; }
  bool has(std::string_view name) const;
  /// Index of a block; throws naming the closest blocks when absent.
  int index(std::string_view name) const;
  /// First column of a block, and its size (resolve once, outside the loop).
  int offset(std::string_view name) const { return offsets_[static_cast<std::size_t>(index(name))]; }
  int size(std::string_view name) const { return blocks_[static_cast<std::size_t>(index(name))].size; }
  /// The block's part of a solution x (size n), e.g. layout.segment(x, "qddot").
  template <class Vector>
  auto segment(Vector& x, std::string_view name) const {
    const int i = index(name);
    return x.segment(offsets_[static_cast<std::size_t>(i)], blocks_[static_cast<std::size_t>(i)].size);
  }
  /// One name per variable ("qddot[LHipSag]" when the model names them, else "qddot[3]"), for logs.
  std::vector<std::string> variableNames(const model::ModelInterface* model = nullptr) const;

  /// The task on this layout's x (see the header). Throws std::invalid_argument as listed there.
  tasks::Task::Ptr place(const tasks::Task::Ptr& task) const;
  constraints::Constraint::Ptr place(const constraints::Constraint::Ptr& constraint) const;
  template <tasks::TaskPointer T>
  tasks::Task::Ptr operator()(const T& task) const {
    return place(tasks::Task::Ptr(task));
  }
  template <constraints::ConstraintPointer C>
    requires(!tasks::TaskPointer<C>)
  constraints::Constraint::Ptr operator()(const C& constraint) const {
    return place(constraints::Constraint::Ptr(constraint));
  }

  /// Column segments of a declared block list in this layout: (first column in the task, in x, count).
  struct Segment {
    int local = 0, global = 0, size = 0;
  };
  std::vector<Segment> segments(const Blocks& declared, const std::string& owner) const;

 private:
  Blocks blocks_;
  std::vector<int> offsets_;
  std::vector<std::string> names_;
  int n_ = 0;
};

}  // namespace mot::stack

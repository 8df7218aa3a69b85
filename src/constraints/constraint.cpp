#include "mot/constraints/constraint.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "mot/common/math.h"

namespace mot::constraints {

Constraint::Constraint(std::string name, int n, int rows, bool has_bounds) : name_(std::move(name)), n_(n) {
  if (n < 0 || rows < 0) throw std::invalid_argument("constraint '" + name_ + "': negative size");
  A_.setZero(rows, n);
  lA_.setConstant(rows, -kInf);
  uA_.setConstant(rows, kInf);
  if (has_bounds) {
    lower_.setConstant(n, -kInf);
    upper_.setConstant(n, kInf);
  }
}

void Constraint::setBlocks(Blocks blocks) {
  checkBlocks(blocks, n_, "constraint '" + name_ + "'");
  blocks_ = std::move(blocks);
}

const std::vector<Constraint::Ptr>& Constraint::childConstraints() const {
  static const std::vector<Ptr> none;
  return none;
}

const std::vector<tasks::Task::Ptr>& Constraint::childTasks() const {
  static const std::vector<tasks::Task::Ptr> none;
  return none;
}

void Constraint::afterSolve(const Eigen::Ref<const Eigen::VectorXd>&) {}

std::vector<std::string> Constraint::signalNames() const { return {}; }

void Constraint::signals(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::VectorXd>) const {}

const std::vector<std::string>& Constraint::externalWrenchLinks() const {
  static const std::vector<std::string> none;
  return none;
}

void Constraint::setExternalWrench(int, const Eigen::Matrix<double, 6, 1>&) {
  throw std::logic_error("constraint '" + name_ + "' reads no external wrench");
}

void Constraint::update() {
  for (const auto& t : childTasks()) t->update();
  for (const auto& c : childConstraints()) c->update();
  updateNode();
}

void Constraint::updateNode() {
  if (!active_) {
    deactivate();
    whileInactive();
    return;
  }
  computeConstraint();
}

void Constraint::deactivate() {
  A_.setZero();
  lA_.setConstant(-kInf);
  uA_.setConstant(kInf);
  lower_.setConstant(-kInf);
  upper_.setConstant(kInf);
}

double Constraint::violation(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != n_) throw std::invalid_argument("constraint '" + name_ + "': violation needs x of size n");
  double v = 0.0;
  for (int i = 0; i < lower_.size(); ++i) v = std::max({v, lower_[i] - x[i], x[i] - upper_[i]});
  for (int i = 0; i < A_.rows(); ++i) {
    const double ax = A_.row(i).dot(x);
    v = std::max({v, lA_[i] - ax, ax - uA_[i]});
  }
  return v;
}

std::string Constraint::rowName(int row) const { return name_ + "[" + std::to_string(row) + "]"; }

}  // namespace mot::constraints

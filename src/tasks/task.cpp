#include "mot/tasks/task.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace mot::tasks {

Task::Task(std::string name, int rows, int n, bool has_linear_term) : name_(std::move(name)) {
  if (rows < 0 || n < 0) throw std::invalid_argument("task '" + name_ + "': negative size");
  A_.setZero(rows, n);
  b_.setZero(rows);
  W_.setIdentity(rows, rows);
  W_user_.setIdentity(rows, rows);
  weight_sqrt_.setIdentity(rows, rows);
  weight_scratch_.setZero(rows, rows);
  if (has_linear_term) c_.setZero(n);
  mask_.assign(static_cast<std::size_t>(n), true);
  residual_.setZero(rows);
  weighted_residual_.setZero(rows);
}

void Task::setBlocks(Blocks blocks) {
  checkBlocks(blocks, n(), "task '" + name_ + "'");
  blocks_ = std::move(blocks);
}

const std::vector<Task::Ptr>& Task::children() const {
  static const std::vector<Ptr> none;
  return none;
}

void Task::afterSolve(const Eigen::Ref<const Eigen::VectorXd>&) {}

std::string Task::rowLabel(int row) const { return std::to_string(row); }

Eigen::Ref<const Eigen::VectorXd> Task::trackingError() const {
  return Eigen::Map<const Eigen::VectorXd>(nullptr, 0);
}

std::optional<TrackedPoint> Task::trackedPoint() const { return std::nullopt; }

void Task::setPointReference(const Eigen::Vector3d&, const Eigen::Vector3d&, const Eigen::Vector3d&) {
  throw std::logic_error("task '" + name_ + "' has no point reference (a CoM or Cartesian task has one)");
}

Sensor Task::sensor() const { return {}; }

void Task::setSensed(const Eigen::Ref<const Eigen::VectorXd>&) {
  throw std::logic_error("task '" + name_ + "' reads no sensor");
}

std::vector<std::string> Task::signalNames() const { return {}; }

void Task::signals(Eigen::Ref<Eigen::VectorXd>) const {}

std::string Task::expression(const std::function<std::string(const Task&)>&) const { return name_; }

void Task::update() {
  for (const Ptr& child : children()) child->update();
  updateNode();
}

void Task::updateNode() {
  if (!active_) {
    A_.setZero();
    b_.setZero();
    c_.setZero();
    return;
  }
  computeAB();
  if (masked_) applyMask();
}

void Task::applyMask() {
  for (int i = 0; i < n(); ++i) {
    if (!mask_[static_cast<std::size_t>(i)]) {
      A_.col(i).setZero();
      if (c_.size() > 0) c_[i] = 0.0;
    }
  }
}

void Task::setWeight(double w) {
  if (!(w >= 0.0) || !std::isfinite(w))
    throw std::invalid_argument("task '" + name_ + "': weight must be finite and >= 0");
  setUserWeight(w * Eigen::MatrixXd::Identity(rows(), rows()), true, w);
}

void Task::setWeight(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  if (M.rows() != rows() || M.cols() != rows())
    throw std::invalid_argument("task '" + name_ + "': weight must be " + std::to_string(rows()) + " x " +
                                std::to_string(rows()) + ", got " + std::to_string(M.rows()) + " x " +
                                std::to_string(M.cols()));
  if (!M.allFinite() || (M - M.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + M.cwiseAbs().maxCoeff()))
    throw std::invalid_argument("task '" + name_ + "': weight must be finite and symmetric");
  setUserWeight(M, false, 1.0);
}

void Task::setUserWeight(const Eigen::Ref<const Eigen::MatrixXd>& M, bool scalar, double value) {
  Eigen::MatrixXd S;
  if (scalar) {
    S = std::sqrt(value) * Eigen::MatrixXd::Identity(rows(), rows());
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
    if (rows() > 0 && eig.eigenvalues().minCoeff() < -1e-12 * (1.0 + eig.eigenvalues().cwiseAbs().maxCoeff()))
      throw std::invalid_argument("task '" + name_ + "': weight must be positive semi-definite");
    S = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
  }
  W_user_ = M;
  weight_sqrt_ = S;
  user_weight_scalar_ = scalar;
  user_weight_value_ = value;
  if (!composite_) W_ = W_user_;
}

void Task::composeWeight(const Eigen::MatrixXd& inner) {
  if (user_weight_scalar_) {
    W_ = user_weight_value_ * inner;
  } else {
    weight_scratch_.noalias() = inner * weight_sqrt_;
    W_.noalias() = weight_sqrt_ * weight_scratch_;
  }
}

void Task::setLambda(double lambda) {
  if (!(lambda >= 0.0) || !std::isfinite(lambda))
    throw std::invalid_argument("task '" + name_ + "': lambda must be finite and >= 0");
  lambda_ = lambda;
}

void Task::setActiveJointsMask(const std::vector<bool>& mask) {
  if (static_cast<int>(mask.size()) != n())
    throw std::invalid_argument("task '" + name_ + "': joint mask must have size " + std::to_string(n()) +
                                ", got " + std::to_string(mask.size()));
  mask_ = mask;
  masked_ = false;
  for (bool m : mask_) masked_ = masked_ || !m;
}

double Task::computeCost(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != n())
    throw std::invalid_argument("task '" + name_ + "': computeCost needs x of size " + std::to_string(n()));
  residual_.noalias() = A_ * x;
  residual_ -= b_;
  weighted_residual_.noalias() = W_ * residual_;
  double cost = 0.5 * residual_.dot(weighted_residual_);
  if (c_.size() > 0) cost += c_.dot(x);
  return cost;
}

}  // namespace mot::tasks

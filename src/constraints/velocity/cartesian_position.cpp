#include "mot/constraints/velocity/cartesian_position.h"
#include "mot/common/names.h"

#include <limits>
#include <stdexcept>

namespace mot::constraints::velocity {
namespace {
void check(const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& N, const Eigen::Ref<const Eigen::VectorXd>& d,
           double dt, double gain) {
  if (N.cols() != 3 || N.rows() != d.size())
    throw std::invalid_argument("CartesianPosition '" + name + "': N must be k x 3 and d of size k");
  if (!(dt > 0.0) || !(gain > 0.0 && gain <= 1.0))
    throw std::invalid_argument("CartesianPosition '" + name + "': needs dt > 0 and gain in (0, 1]");
}
}  // namespace

CartesianPosition::CartesianPosition(model::ModelRef model, std::string_view link,
                                     const Eigen::Ref<const Eigen::MatrixXd>& N, const Eigen::Ref<const Eigen::VectorXd>& d,
                                     double dt, std::string_view base_link, double gain, std::string name)
    : Constraint(orLinkName(std::move(name), link), model->nv(), static_cast<int>(N.rows()), false),
      model_(model),
      dt_(dt),
      gain_(gain) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  check(this->name(), N, d, dt, gain);
  link_ = model->linkId(link);
  base_ = base_link == "world" ? -1 : model->linkId(base_link);
  N_ = N;
  d_ = d;
  J_.setZero(6, model->nv());
  Jp_.setZero(3, model->nv());
}

CartesianPosition::CartesianPosition(model::ModelRef model, CoM, const Eigen::Ref<const Eigen::MatrixXd>& N,
                                     const Eigen::Ref<const Eigen::VectorXd>& d, double dt, double gain,
                                     std::string name)
    : Constraint(std::move(name), model->nv(), static_cast<int>(N.rows()), false),
      model_(model),
      com_(true),
      dt_(dt),
      gain_(gain) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  check(this->name(), N, d, dt, gain);
  N_ = N;
  d_ = d;
  J_.setZero(6, model->nv());
  Jp_.setZero(3, model->nv());
}

void CartesianPosition::setPlanes(const Eigen::Ref<const Eigen::MatrixXd>& N, const Eigen::Ref<const Eigen::VectorXd>& d) {
  if (N.rows() != N_.rows() || N.cols() != 3 || d.size() != d_.size())
    throw std::invalid_argument("CartesianPosition '" + name() + "': planes must keep their number");
  N_ = N;
  d_ = d;
}

void CartesianPosition::computeConstraint() {
  Eigen::Vector3d p;
  if (com_) {
    model_.getCOM(p);
    model_.getCOMJacobian(Jp_);
  } else {
    Eigen::Isometry3d T;
    if (base_ < 0) {
      model_.getPose(link_, T);
      model_.getJacobian(link_, J_);
    } else {
      model_.getPose(link_, base_, T);
      model_.getRelativeJacobian(link_, base_, J_);
    }
    p = T.translation();
    Jp_ = J_.topRows<3>();
  }
  A_.noalias() = N_ * Jp_;
  uA_ = d_;
  uA_.noalias() -= N_ * p;
  uA_ *= gain_ / dt_;
  lA_.setConstant(-std::numeric_limits<double>::infinity());
}

}  // namespace mot::constraints::velocity

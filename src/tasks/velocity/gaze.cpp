#include "mot/tasks/velocity/gaze.h"
#include "mot/common/names.h"

#include <stdexcept>

#include "mot/common/math.h"
#include "mot/tasks/gaze_rows.h"

namespace mot::tasks::velocity {

Gaze::Gaze(model::ModelRef model, std::string_view link, const Eigen::Vector3d& axis, std::string name)
    : Task(orLinkName(std::move(name), link), 3, model->nv()), feature_(model, link) {
  setBlocks({{kVelocityBlock, model->nv()}});  // x = v: mixing families is refused (AutoStack)
  keepAlive(model.ptr());
  if (!(axis.norm() > 0) || !axis.allFinite())
    throw std::invalid_argument("velocity::Gaze '" + this->name() + "': the axis must be finite and non-zero");
  axis_ = axis.normalized();
  B_.setZero(3, model->nv());
  feature_.update();
  target_ = feature_.pose() * axis_;
}

void Gaze::computeAB() {
  feature_.update();
  if (!rows_.compute(feature_.pose(), feature_.J(), target_, B_, A_)) {  // the target at the link origin
    A_.setZero();
    b_.setZero();
    s_ = axis_;
    error_.setZero();
    return;
  }
  s_ = rows_.s;
  error_ = sphereError(s_, axis_);  // the geodesic error from s to the axis (mot/common/math.h)
  b_ = lambda_ * error_;
}

}  // namespace mot::tasks::velocity

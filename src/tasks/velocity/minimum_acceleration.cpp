#include "mot/tasks/velocity/minimum_acceleration.h"

#include <stdexcept>

namespace mot::tasks::velocity {

MinimumAcceleration::MinimumAcceleration(int n, std::string name) : Task(std::move(name), n, n) {
  setBlocks({{kVelocityBlock, n}});  // x = v: mixing families is refused (AutoStack)
  A_.setIdentity();
  previous_.setZero(n);
}

void MinimumAcceleration::setPreviousSolution(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != n())
    throw std::invalid_argument("MinimumAcceleration '" + name() + "': previous solution must have size " +
                                std::to_string(n()));
  previous_ = x;
}

void MinimumAcceleration::computeAB() {
  A_.setIdentity();
  b_ = previous_;
}

}  // namespace mot::tasks::velocity

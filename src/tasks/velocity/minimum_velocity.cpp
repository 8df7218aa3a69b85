#include "mot/tasks/velocity/minimum_velocity.h"

namespace mot::tasks::velocity {

MinimumVelocity::MinimumVelocity(int n, std::string name) : Task(std::move(name), n, n) {
  setBlocks({{kVelocityBlock, n}});  // x = v: mixing families is refused (AutoStack)
  A_.setIdentity();
}

void MinimumVelocity::computeAB() {
  A_.setIdentity();
  b_.setZero();
}

}  // namespace mot::tasks::velocity

#include "common/test_utils.h"

#include <cmath>

namespace mot::testing {

std::string modelPath(const std::string& relative) { return std::string(MOT_MODELS_DIR) + "/" + relative; }

Eigen::VectorXd randomConfiguration(const mot::model::ModelInterface& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd q(model.nq());
  model.neutral(q);
  int start = 0;
  if (model.isFloatingBase()) {
    for (int i = 0; i < 3; ++i) q[i] = unit(rng) - 0.5;
    std::normal_distribution<double> normal;
    Eigen::Vector4d quat(normal(rng), normal(rng), normal(rng), normal(rng));
    q.segment<4>(3) = quat.normalized();
    start = 7;
  }
  for (int i = start; i < model.nq(); ++i) {
    double lo = model.qMin()[i], hi = model.qMax()[i];
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -M_PI, hi = M_PI;
    q[i] = lo + (hi - lo) * unit(rng);
  }
  return q;
}

}  // namespace mot::testing

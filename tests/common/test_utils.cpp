#include "common/test_utils.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <cmath>

namespace mot::testing {

Eigen::Isometry3d randomPose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  T.linear() = Eigen::Quaterniond(Eigen::Vector4d::NullaryExpr([&](Eigen::Index) { return u(rng); }).normalized()).toRotationMatrix();
  return T;
}

mot::model::LoadOptions loadOptions(bool floating_base, const std::string& srdf_path) {
  mot::model::LoadOptions options;
  options.floating_base = floating_base;
  options.srdf_path = srdf_path;
  return options;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

std::string writeTempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

void expectInvalidArgument(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one with '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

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

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string exampleText(const std::string& name, const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::string text = readText(std::string(MOT_SOURCE_DIR) + "/examples/" + name);
  const std::string relative = "../../shared/models/";
  for (std::size_t at; (at = text.find(relative)) != std::string::npos;) text.replace(at, relative.size(), modelPath(""));
  for (const auto& [from, to] : replacements) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("exampleText(" + name + "): no '" + from + "'");
    text.replace(at, from.size(), to);
  }
  return text;
}

void RandomMotion::set(const Eigen::VectorXd& q_at) const {
  model->setJointPosition(q_at);
  model->setJointVelocity(v);
  model->update();
}

Eigen::VectorXd RandomMotion::along(double t) const {
  Eigen::VectorXd out(q.size());
  model->integrate(q, v, t, out);
  return out;
}

RandomMotion randomComanMotion(std::mt19937& rng) {
  RandomMotion s{mot::model::loadModel(modelPath("coman/coman_floating_base.urdf")), {}, {}};
  s.q = randomConfiguration(*s.model, rng);
  std::normal_distribution<double> n(0.0, 1.0);
  s.v.resize(s.model->nv());
  for (auto& x : s.v) x = n(rng);
  s.set(s.q);
  return s;
}

}  // namespace mot::testing

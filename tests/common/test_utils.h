#pragma once
// Shared test helpers: where the robot models are, random configurations, rotation error.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mot/common/math.h"
#include "mot/model/model_interface.h"

namespace mot::testing {

/// Path of a file under ../shared/models, e.g. model("coman/coman.urdf").
std::string modelPath(const std::string& relative);

/// Load options with a floating base or not and an SRDF (the other fields at their defaults).
mot::model::LoadOptions loadOptions(bool floating_base, const std::string& srdf_path);

/// A configuration drawn uniformly inside the joint limits (±π where unbounded), with a random base
/// pose (position in a 1 m cube, uniform random unit quaternion) on a floating base.
Eigen::VectorXd randomConfiguration(const mot::model::ModelInterface& model, std::mt19937& rng);

/// A model at a state: the state set and the model updated by set(q) (v kept).
struct RandomMotion {
  std::shared_ptr<mot::model::ModelInterface> model;
  Eigen::VectorXd q, v;
  void set(const Eigen::VectorXd& q_at) const;
  /// q ⊕ v t on the model's manifold: the configurations a central difference along v steps to (t = ±eps).
  Eigen::VectorXd along(double t) const;
};
/// The floating-base COMAN at randomConfiguration() with v ~ N(0, 1) per coordinate, updated: the state the
/// tasks' finite-difference tests differentiate along.
RandomMotion randomComanMotion(std::mt19937& rng);

/// The whole text of a file (empty if it cannot be read).
std::string readText(const std::string& path);
/// examples/<name> with its relative model paths (../../shared/models/...) made absolute, so that the text
/// can be edited and written anywhere. Throws if a `replacements` pair's first text is not found.
std::string exampleText(const std::string& name, const std::vector<std::pair<std::string, std::string>>& replacements = {});

/// A pose with its position in the cube [−spread, spread]³ and a random orientation.
Eigen::Isometry3d randomPose(std::mt19937& rng, double spread);

/// The message of the exception f throws, or "(no exception)".
std::string messageOf(const std::function<void()>& f);
/// Writes `text` to a file `name` in GoogleTest's temporary folder; returns its path.
std::string writeTempFile(const std::string& name, const std::string& text);

/// Runs f, expecting std::invalid_argument whose message contains `part` (a GoogleTest failure otherwise).
void expectInvalidArgument(const std::function<void()>& f, const std::string& part);

using mot::rotationLog;

}  // namespace mot::testing

#pragma once
// Shared test helpers: where the robot models are, random configurations, rotation error.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <string>

#include "mot/common/math.h"
#include "mot/model/model_interface.h"

namespace mot::testing {

/// Path of a file under ../shared/models, e.g. model("coman/coman.urdf").
std::string modelPath(const std::string& relative);

/// A configuration drawn uniformly inside the joint limits (±π where unbounded), with a random base
/// pose (position in a 1 m cube, uniform random unit quaternion) on a floating base.
Eigen::VectorXd randomConfiguration(const mot::model::ModelInterface& model, std::mt19937& rng);

using mot::rotationLog;

}  // namespace mot::testing

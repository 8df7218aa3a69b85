#pragma once
// Central finite differences on the model's manifold: column i moves q along e_i with integrate().
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>

#include "mot/model/model_interface.h"

namespace mot::testing {

/// d/dv_i of a vector quantity f(model) (model updated at q ⊕ ±h e_i); restores the model at q.
Eigen::MatrixXd finiteDifference(mot::model::ModelInterface& model, const Eigen::VectorXd& q,
                                 const std::function<Eigen::VectorXd(const mot::model::ModelInterface&)>& f,
                                 double h = 1e-6);

/// 6 x nv: [d position ; angular rate] of a pose f(model), world-aligned (rotation rate from log(R+ R−ᵀ)).
Eigen::MatrixXd finiteDifferencePose(mot::model::ModelInterface& model, const Eigen::VectorXd& q,
                                     const std::function<Eigen::Isometry3d(const mot::model::ModelInterface&)>& f,
                                     double h = 1e-6);

}  // namespace mot::testing

#include "mot/constraints/force/friction_cones.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mot::constraints::force {

FrictionCones::FrictionCones(mot::force::ContactsRef contacts, double mu, ConeLinearization linearization,
                             double min_normal_force, std::string name)
    : FrictionCones(contacts, Eigen::VectorXd::Constant(contacts->size(), mu), linearization, min_normal_force,
                    std::move(name)) {}

FrictionCones::FrictionCones(mot::force::ContactsRef contacts, const Eigen::Ref<const Eigen::VectorXd>& mu,
                             ConeLinearization linearization, double min_normal_force, std::string name)
    : Constraint(std::move(name), contacts->n(), 5 * contacts->size(), false),
      contacts_(contacts),
      linearization_(linearization),
      min_normal_force_(0) {
  keepAlive(contacts.ptr());
  setBlocks(contacts->blocks());
  setFrictionCoefficient(mu);
  setMinimumNormalForce(min_normal_force);
}

void FrictionCones::setFrictionCoefficient(const Eigen::Ref<const Eigen::VectorXd>& mu) {
  if (mu.size() != contacts_.size() || !mu.allFinite() || (mu.array() <= 0).any())
    throw std::invalid_argument("force::FrictionCones '" + name() + "': need one finite μ > 0 per contact (" +
                                std::to_string(contacts_.size()) + ")");
  mu_ = mu;
}

void FrictionCones::setMinimumNormalForce(double f_min) {
  if (!std::isfinite(f_min) || f_min < 0)
    throw std::invalid_argument("force::FrictionCones '" + name() + "': the minimum normal force must be finite, >= 0");
  min_normal_force_ = f_min;
}

void FrictionCones::setWorldNormal(const Eigen::Vector3d& normal) {
  if (!normal.allFinite() || !(normal.norm() > 1e-12))
    throw std::invalid_argument("force::FrictionCones '" + name() + "': the world normal must be finite and non-zero");
  const Eigen::Vector3d z = normal.normalized();
  world_R_ = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
  world_normal_ = true;
}

double FrictionCones::pyramidCoefficient(int contact) const {
  const double mu = mu_[contact];
  return linearization_ == ConeLinearization::Inscribed ? mu / std::sqrt(2.0) : mu;
}

void FrictionCones::computeConstraint() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Eigen::Isometry3d T;
  Eigen::Matrix<double, 6, 1> local;
  for (int i = 0; i < contacts_.size(); ++i) {
    contacts_.pose(i, T);
    if (world_normal_) T.linear() = world_R_;
    const double m = pyramidCoefficient(i);
    const int r = 5 * i;
    // ±f_x − μ' f_z ≤ 0, ±f_y − μ' f_z ≤ 0, f_z ≥ f_min (local frame)
    const double faces[4][3] = {{1, 0, -m}, {-1, 0, -m}, {0, 1, -m}, {0, -1, -m}};
    for (int k = 0; k < 4; ++k) {
      local << faces[k][0], faces[k][1], faces[k][2], 0, 0, 0;
      contacts_.localRow(i, T.linear(), local.head(contacts_.wrenchSize()), A_.row(r + k));
      lA_[r + k] = -inf;
      uA_[r + k] = 0;
    }
    local << 0, 0, 1, 0, 0, 0;
    contacts_.localRow(i, T.linear(), local.head(contacts_.wrenchSize()), A_.row(r + 4));
    lA_[r + 4] = min_normal_force_;
    uA_[r + 4] = inf;
  }
}

std::string FrictionCones::rowName(int row) const {
  static const char* const kFaces[5] = {"fx+", "fx-", "fy+", "fy-", "fz_min"};
  if (row < 0 || row >= rows()) return Constraint::rowName(row);
  return name() + "[" + contacts_.linkName(row / 5) + "]." + kFaces[row % 5];
}

}  // namespace mot::constraints::force

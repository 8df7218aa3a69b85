#pragma once
// The rigid bodies of a URDF as dynamics libraries build them (Pinocchio, MuJoCo's URDF import):
//  - a link attached by a fixed joint moves with its parent, so its inertial is merged into the nearest
//    ancestor that moves on its own (its "host": a link on a moving or floating joint, or the root),
//    expressed in the host's frame: m = Σ mᵢ, c = Σ mᵢ cᵢ / m, I = Σ (Rᵢ Iᵢ Rᵢᵀ + mᵢ (|dᵢ|² 1 − dᵢ dᵢᵀ)),
//    dᵢ = cᵢ − c. The link stays a frame; zero-inertia sensor and camera frames then cost nothing.
//  - a host whose merged inertia is still not a physical one (a non-positive principal moment, a moment
//    larger than the sum of the other two, or a moving body without mass) is bounded to the nearest valid
//    one: the moments projected onto the triangle inequality and raised to kMinInertia, the mass raised to
//    kMinMass. Each bound is reported (URDF link and line, and by how much), never refused.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "urdf_description.h"

namespace mot::model::detail {

/// The floors of a bounded body: far below any real part, above MuJoCo's mjMINVAL (1e-15).
inline constexpr double kMinMass = 1e-9;      // kg
inline constexpr double kMinInertia = 1e-12;  // kg m²

struct BodyInertia {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< in the host link's frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about com, host-frame axes
};

struct MergedInertia {
  std::vector<int> host;             ///< per link: the link whose body carries its mass (itself for a host)
  std::vector<BodyInertia> body;     ///< per link: the merged inertial of a host, zero for the others
  std::vector<std::string> bounded;  ///< one line per bounded host (URDF file, link, line, what changed)
};

/// Merges fixed-joint links into their hosts and bounds what MuJoCo would refuse. `floating_base`: the
/// root moves (a free joint is added on it). `origin` names the file in the reports.
MergedInertia mergeInertia(const UrdfDescription& urdf, bool floating_base, const std::string& origin);

}  // namespace mot::model::detail

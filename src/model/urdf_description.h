#pragma once
// A URDF read with urdfdom into a plain tree, in the file's joint order, with the limits MoT needs
// (position, velocity and effort: MuJoCo's own URDF import drops velocity limits). Backend-agnostic: a
// backend turns it into its own model (the MuJoCo backend writes MJCF from it).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace mot::model::detail {

enum class JointType { Fixed, Revolute, Continuous, Prismatic, Floating };

/// A URDF <collision> element reduced to what a physics engine needs. Meshes are kept by file name only
/// (the shared models ship none; a backend may skip them).
struct CollisionShape {
  enum class Type { Box, Cylinder, Sphere, Capsule, Mesh };
  Type type = Type::Box;
  Eigen::Isometry3d link_T_shape = Eigen::Isometry3d::Identity();  ///< <origin>, in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: full extents; cylinder/capsule: (radius, length, 0); sphere: (radius, 0, 0); mesh: its scale
  std::string mesh;                                ///< the mesh file name (Mesh only)
};

struct UrdfLink {
  std::string name;
  int line = 0;                     ///< of the <link> element in the file (messages and warnings)
  int joint_line = 0;               ///< of the <joint> element from the parent
  int parent = -1;                  ///< index of the parent link, −1 for the root
  std::vector<int> children;        ///< in the file's joint order
  // joint from the parent (unused for the root)
  std::string joint_name;
  JointType joint_type = JointType::Fixed;
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double lower = 0, upper = 0, velocity = 0, effort = 0;
  bool has_limits = false;
  double damping = 0, friction = 0;  ///< <dynamics>: N m s/rad (N s/m), N m (N)
  std::string mimic_joint;           ///< <mimic joint=...>: the joint this one follows (empty: none)
  double mimic_multiplier = 1, mimic_offset = 0;
  // inertial, expressed in the link frame (mass >= 0 and finite: checked on reading)
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the CoM, link-frame axes
  std::vector<CollisionShape> collisions;              ///< in the file's order
};

struct UrdfDescription {
  std::string name;
  std::vector<UrdfLink> links;  ///< links[0] is the root
};

/// Whether `link` hangs from the world: the root, or a child of a root link named "world" (which is the world).
inline bool attachedToWorld(const UrdfDescription& urdf, const UrdfLink& link) {
  return link.parent < 0 || urdf.links[static_cast<std::size_t>(link.parent)].name == "world";
}

/// Reads a URDF file; throws std::invalid_argument naming the file (and the line, for malformed XML).
UrdfDescription readUrdf(const std::string& path);
/// Reads URDF text; `origin` names it in messages.
UrdfDescription readUrdfString(const std::string& text, const std::string& origin);

}  // namespace mot::model::detail

#pragma once
// Collision meshes: the URDF's <mesh filename="..." scale="..."/> read by assimp (STL, OBJ, COLLADA, PLY, glTF
// and the rest it reads), every mesh the file's node tree instantiates, with the nodes' transforms composed
// from the root, in the file's units (COLLADA <unit>), and its up axis turned to z (COLLADA <up_axis>: a
// Y_UP file's y becomes z; Z_UP files are as written; URDF is z-up). MoT collides with a mesh's CONVEX HULL
// (mot/collision/distance.h): what FCL's GJK/EPA measures from the vertices, exact for convex parts and
// conservative (never closer than the surface) for the rest.
//
// Paths: "package://PKG/rest" is looked up as a folder PKG in the URDF's folder and its ancestors (and as
// "rest" beside the URDF); "file://ABS" and absolute paths as given; other paths relative to the URDF.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace mot::collision {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< m, in the mesh's frame (scale applied)
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
};

/// The file `uri` names, resolved as above from the URDF at `urdf_path`; "" when no such file exists.
std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path);

/// Reads a mesh file (its format by extension, any case) and scales it (per axis, non-zero; negative
/// mirrors). Throws std::invalid_argument naming the file (and assimp's reason) on an unreadable or malformed
/// file, an extension assimp does not read, or a mesh without triangles.
std::shared_ptr<const TriangleMesh> readMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace mot::collision

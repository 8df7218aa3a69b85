#include "mot/collision/mesh.h"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mot::collision {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::invalid_argument("mesh '" + path + "': " + why);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& a) {
  Eigen::Matrix4d m;
  m << a.a1, a.a2, a.a3, a.a4, a.b1, a.b2, a.b3, a.b4, a.c1, a.c2, a.c3, a.c4, a.d1, a.d2, a.d3, a.d4;
  return m;
}

// Every mesh the node tree instantiates, in the file's frame: node transforms composed from the root down
// (a mesh used by two nodes appears twice, as it is drawn).
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent, TriangleMesh& out) {
  const Eigen::Matrix4d T = parent * toEigen(node.mTransformation);
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& m = *scene.mMeshes[node.mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
      const aiVector3D& v = m.mVertices[i];
      out.vertices.push_back((T * Eigen::Vector4d(v.x, v.y, v.z, 1.0)).head<3>());
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (aiProcess_Triangulate made the rest triangles)
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], T, out);
}

// Assimp writes its warnings and errors through a logger; MoT reports them itself (the error string).
struct QuietAssimp {
  QuietAssimp() {
    if (!Assimp::DefaultLogger::isNullLogger()) Assimp::DefaultLogger::kill();
  }
};

}  // namespace

std::string resolveMeshPath(const std::string& uri, const std::string& urdf_path) {
  const fs::path dir = fs::absolute(fs::path(urdf_path)).parent_path();
  std::vector<fs::path> candidates;
  if (uri.rfind("package://", 0) == 0) {
    const std::string rest = uri.substr(10);
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash), inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    for (fs::path d = dir; !d.empty(); d = d.parent_path()) {
      if (d.filename() == package) candidates.push_back(d / inside);
      candidates.push_back(d / package / inside);
      if (d == d.parent_path()) break;
    }
    candidates.push_back(dir / inside);
  } else if (uri.rfind("file://", 0) == 0) {
    candidates.push_back(uri.substr(7));
  } else {
    const fs::path p(uri);
    candidates.push_back(p.is_absolute() ? p : dir / p);
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.string();
  }
  return "";
}

std::shared_ptr<const TriangleMesh> readMesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!scale.allFinite() || !(scale.array() != 0).all()) fail(path, "the scale must be finite and non-zero (negative: mirrored)");
  if (!std::ifstream(path, std::ios::binary)) fail(path, "cannot be read");
  static const QuietAssimp quiet;
  Assimp::Importer importer;
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext.empty() || !importer.IsExtensionSupported(ext))
    fail(path, "unknown mesh format '" + ext + "' (MoT reads what assimp reads: .stl, .obj, .dae, .ply, .glb, ...)");
  // No aiProcess_PreTransformVertices: the node walk below composes the transforms itself. Points and lines
  // are dropped; identical vertices joined (fewer hull points).
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    fail(path, std::string("assimp cannot read it: ") + importer.GetErrorString());
  // COLLADA: assimp applies the file's <unit> and turns its <up_axis> into its own Y-up frame (a Z_UP file is
  // rotated -90° about x). URDF and MoT are Z-up: rotating back +90° about x makes a Z_UP file's data
  // unchanged and puts a Y_UP file's up axis on z, as the file asks.
  Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
  if (ext == ".dae") root.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  auto mesh = std::make_shared<TriangleMesh>();
  collect(*scene, *scene->mRootNode, root, *mesh);
  if (mesh->triangles.empty()) fail(path, "no triangles");
  for (auto& v : mesh->vertices) {
    if (!v.allFinite()) fail(path, "a vertex is not finite");
    v = v.cwiseProduct(scale);
  }
  return mesh;
}

}  // namespace mot::collision

#include "mot/collision/robot_geometry.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include <cctype>
#include <filesystem>

#include "../model/urdf_description.h"
#include "mot/model/mujoco/mujoco_model.h"
#include "mot/common/names.h"

namespace mot::collision {

namespace {

using model::detail::CollisionShape;
using model::detail::JointType;

// A URDF collision as a shape: primitives always; a mesh when its file exists (read once per file and scale).
bool toShape(const CollisionShape& c, Shape& s, const std::string& urdf_path,
             std::map<std::string, std::shared_ptr<const TriangleMesh>>& cache) {
  switch (c.type) {
    case CollisionShape::Type::Box: s = Shape::box(c.size, c.link_T_shape); return true;
    case CollisionShape::Type::Sphere: s = Shape::sphere(c.size[0], c.link_T_shape); return true;
    case CollisionShape::Type::Capsule: s = Shape::capsule(c.size[0], c.size[1], c.link_T_shape); return true;
    case CollisionShape::Type::Cylinder:
      s = Shape{Shape::Type::Cylinder, Eigen::Vector3d(c.size[0], c.size[1], 0), c.link_T_shape, "", nullptr};
      return true;
    case CollisionShape::Type::Mesh: {
      const std::string path = resolveMeshPath(c.mesh, urdf_path);
      if (path.empty()) return false;  // absent (the shared models ship none): the link is fitted instead
      std::ostringstream key;
      key << path << '|' << c.size.transpose();
      auto& mesh = cache[key.str()];
      if (!mesh) mesh = readMesh(path, c.size);
      s = Shape::convexMesh(mesh, c.link_T_shape);
      return true;
    }
  }
  return false;
}

}  // namespace

// An MJCF robot's geometry: the colliding geoms (contype or conaffinity set; not the visual meshes) of each
// body, as MuJoCo compiled them (a mesh's vertices in its geom's frame). Bodies are links; every body is its
// own rigid body (MuJoCo has no fixed joints: a jointless body moves with its parent, and MuJoCo never
// collides a body with its parent).
void RobotGeometry::fromMjcf(const model::ModelInterface& model, const std::string& path) {
  const auto* mujoco_model = dynamic_cast<const model::mujoco::MujocoModel*>(&model);
  if (!mujoco_model)
    throw std::invalid_argument("collision geometry of MJCF '" + path + "': the model must be the MuJoCo backend's");
  const mjModel* m = mujoco_model->mujocoModel();
  for (int b = 0; b < m->nbody; ++b) {
    body_parent_.push_back(b == 0 ? -1 : m->body_parentid[b]);
    link_body_[model.linkNames()[static_cast<std::size_t>(b)]] = b;
  }
  std::vector<std::shared_ptr<TriangleMesh>> meshes(static_cast<std::size_t>(m->nmesh));
  for (int b = 1; b < m->nbody; ++b) {
    LinkGeometry g;
    g.link = model.linkNames()[static_cast<std::size_t>(b)];
    g.link_id = b;
    g.body = b;
    if (m->body_jntnum[b] > 0) {
      const char* j = mj_id2name(m, mjOBJ_JOINT, m->body_jntadr[b]);
      g.joint = j ? j : "";
    }
    for (int k = 0; k < m->body_geomnum[b]; ++k) {
      const int id = m->body_geomadr[b] + k;
      if (!m->geom_contype[id] && !m->geom_conaffinity[id]) continue;
      Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
      T.translation() = Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * id);
      const double* q = m->geom_quat + 4 * id;
      T.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
      const double* size = m->geom_size + 3 * id;
      switch (m->geom_type[id]) {
        case mjGEOM_BOX: g.shapes.push_back(Shape::box(2 * Eigen::Vector3d(size[0], size[1], size[2]), T)); break;
        case mjGEOM_SPHERE: g.shapes.push_back(Shape::sphere(size[0], T)); break;
        case mjGEOM_CAPSULE: g.shapes.push_back(Shape::capsule(size[0], 2 * size[1], T)); break;
        case mjGEOM_CYLINDER: g.shapes.push_back(Shape{Shape::Type::Cylinder, Eigen::Vector3d(size[0], 2 * size[1], 0), T, "", nullptr}); break;
        case mjGEOM_MESH: {
          const int mesh = m->geom_dataid[id];
          auto& tm = meshes[static_cast<std::size_t>(mesh)];
          if (!tm) {
            tm = std::make_shared<TriangleMesh>();
            for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
              const float* x = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
              tm->vertices.emplace_back(x[0], x[1], x[2]);
            }
            for (int f = 0; f < m->mesh_facenum[mesh]; ++f) {
              const int* t = m->mesh_face + 3 * (m->mesh_faceadr[mesh] + f);
              tm->triangles.emplace_back(t[0], t[1], t[2]);
            }
          }
          g.shapes.push_back(Shape::convexMesh(tm, T));
          ++meshes_loaded_;
          break;
        }
        default: break;  // planes, ellipsoids, height fields: not robot links' shapes here
      }
    }
    links_.push_back(std::move(g));
  }
}

RobotGeometry::RobotGeometry(const model::ModelInterface& model, const std::string& urdf_path, const FitOptions& options) {
  if (!(options.r_min > 0) || !(options.r_max >= options.r_min) || !(options.density > 0))
    throw std::invalid_argument("collision geometry: r_min > 0, r_max >= r_min and density > 0 are needed");
  std::string ext = std::filesystem::path(urdf_path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".xml" || ext == ".mjcf") {
    if (!options.radius.empty())
      throw std::invalid_argument("collision geometry of MJCF '" + urdf_path + "': radius is for the capsules fitted to URDF links");
    fromMjcf(model, urdf_path);
    return;
  }
  const auto urdf = model::detail::readUrdf(urdf_path);
  std::vector<std::string> urdf_names;
  for (const auto& l : urdf.links) urdf_names.push_back(l.name);
  for (const auto& [name, r] : options.radius) {
    findNameOrThrow(name, urdf_names, "link (collision radius)");
    if (!(r > 0) || !std::isfinite(r))
      throw std::invalid_argument("collision geometry: the radius of link '" + name + "' must be > 0 (got " + std::to_string(r) + ")");
  }
  // Bodies: links joined by fixed joints share their parent's body.
  std::vector<int> body(urdf.links.size(), -1);
  for (std::size_t i = 0; i < urdf.links.size(); ++i) {  // parents come before children (depth-first order)
    const auto& l = urdf.links[i];
    if (l.parent < 0) {
      body[i] = 0;
      body_parent_.push_back(-1);
    } else if (l.joint_type == JointType::Fixed) {
      body[i] = body[static_cast<std::size_t>(l.parent)];
    } else {
      body[i] = static_cast<int>(body_parent_.size());
      body_parent_.push_back(body[static_cast<std::size_t>(l.parent)]);
    }
    link_body_[l.name] = body[i];
  }
  // Every link's URDF shapes (primitives, and the meshes whose files exist).
  std::map<std::string, std::shared_ptr<const TriangleMesh>> meshes;
  std::vector<std::vector<Shape>> urdf_shapes(urdf.links.size());
  for (std::size_t i = 0; i < urdf.links.size(); ++i)
    for (const auto& c : urdf.links[i].collisions) {
      Shape s;
      if (toShape(c, s, urdf_path, meshes)) {
        urdf_shapes[i].push_back(s);
        if (c.type == CollisionShape::Type::Mesh) ++meshes_loaded_;
      } else {
        ++meshes_skipped_;
      }
    }
  // A body with URDF shapes on any of its links (a foot's box) is drawn by them alone: its other links (sole
  // and toe frames) are not fitted.
  std::vector<char> has_primitives(body_parent_.size(), 0);
  for (std::size_t i = 0; i < urdf.links.size(); ++i)
    if (!urdf_shapes[i].empty()) has_primitives[static_cast<std::size_t>(body[i])] = 1;
  for (std::size_t i = 0; i < urdf.links.size(); ++i) {
    const auto& l = urdf.links[i];
    const auto& names = model.linkNames();
    const auto it = std::find(names.begin(), names.end(), l.name);
    if (it == names.end()) continue;  // the URDF's "world"
    LinkGeometry g;
    g.link = l.name;
    g.link_id = static_cast<int>(it - names.begin());
    g.body = body[i];
    g.joint = l.joint_name;
    g.shapes = urdf_shapes[i];
    if (g.shapes.empty() && !has_primitives[static_cast<std::size_t>(g.body)]) {
      g.fitted = true;
      const auto given = options.radius.find(l.name);
      for (const int c : l.children) {
        // A floating joint's origin is not a place on the link (the world root and its free base).
        if (urdf.links[static_cast<std::size_t>(c)].joint_type == JointType::Floating) continue;
        const Eigen::Vector3d d = urdf.links[static_cast<std::size_t>(c)].parent_T_joint.translation();
        const double length = d.norm();
        if (length < 0.01) continue;  // a joint at the link's origin: nothing to draw between them
        const double r = given != options.radius.end()
                             ? given->second
                             : std::clamp(std::sqrt(std::max(l.mass, 0.1) / (options.density * M_PI * length)), options.r_min,
                                          options.r_max);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = 0.5 * d;
        T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / length).toRotationMatrix();
        g.shapes.push_back(Shape::capsule(r, length, T));
      }
      if (g.shapes.empty() && l.mass > 0.05) {  // a leaf with mass (a hand): a ball of its mass
        const double r = given != options.radius.end()
                             ? given->second
                             : std::clamp(std::cbrt(3.0 * l.mass / (4.0 * M_PI * options.density)), options.r_min, options.r_max);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = l.com;
        g.shapes.push_back(Shape::sphere(r, T));
      }
    }
    links_.push_back(std::move(g));
  }
}

const LinkGeometry& RobotGeometry::link(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& l : links_) names.push_back(l.link);
  return links_[static_cast<std::size_t>(findNameOrThrow(name, names, "link"))];
}

std::vector<std::pair<int, int>> RobotGeometry::selfCollisionPairs(const model::Srdf& srdf) const {
  std::set<std::pair<int, int>> disabled;  // body pairs
  for (const auto& [a, b] : srdf.disabled_collisions) {
    const auto ia = link_body_.find(a), ib = link_body_.find(b);
    if (ia == link_body_.end() || ib == link_body_.end()) continue;  // an SRDF for a larger model
    disabled.insert(std::minmax(ia->second, ib->second));
  }
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < links_.size(); ++i)
    for (std::size_t j = i + 1; j < links_.size(); ++j) {
      const int a = links_[i].body, b = links_[j].body;
      if (links_[i].shapes.empty() || links_[j].shapes.empty() || a == b) continue;
      if (body_parent_[static_cast<std::size_t>(a)] == b || body_parent_[static_cast<std::size_t>(b)] == a) continue;
      if (disabled.count(std::minmax(a, b))) continue;
      out.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  return out;
}

std::vector<std::pair<int, int>> RobotGeometry::pairsOf(const std::vector<std::pair<std::string, std::string>>& names) const {
  std::vector<std::string> all;
  for (const auto& l : links_) all.push_back(l.link);
  std::vector<std::pair<int, int>> out;
  for (const auto& [a, b] : names) {
    const int i = findNameOrThrow(a, all, "link (collision pair)"), j = findNameOrThrow(b, all, "link (collision pair)");
    for (const int k : {i, j})
      if (links_[static_cast<std::size_t>(k)].shapes.empty())
        throw std::invalid_argument("collision pair " + a + " / " + b + ": link '" + links_[static_cast<std::size_t>(k)].link +
                                    "' has no shapes (no URDF primitive, and nothing to fit a capsule to)");
    if (i == j) throw std::invalid_argument("collision pair " + a + " / " + b + ": a link with itself");
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  return out;
}

}  // namespace mot::collision

#include "mot/model/mujoco/mujoco_model.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>
#include <stdexcept>

#include "../urdf_description.h"
#include "../urdf_inertia.h"
#include "mot/collision/mesh.h"
#include "mot/common/names.h"

namespace mot::model::mujoco {

namespace {

std::atomic<std::size_t> g_warnings{0};
std::mutex g_warning_mutex;
std::string g_last_warning;

void onWarning(const char* message) {
  {
    std::lock_guard<std::mutex> lock(g_warning_mutex);
    g_last_warning = message;
  }
  ++g_warnings;
  std::cerr << "MuJoCo warning: " << message << "\n";
}

// MuJoCo's default error handler calls exit(); MoT turns errors into exceptions (MuJoCo's own Python
// bindings do the same). MoT validates inputs first, so this is the last line of defence.
void onError(const char* message) { throw std::runtime_error(std::string("MuJoCo error: ") + message); }

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!mju_user_warning) mju_user_warning = onWarning;
    if (!mju_user_error) mju_user_error = onError;
  });
}

std::string number(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

// MuJoCo names an element of MoT's generated MJCF ("Element name 'base_link', id 1, line 5"): a body is a
// URDF link of the same name, so the message is given in the user's terms, the URDF's line.
std::string inUrdfTerms(const std::string& mujoco_message, const detail::UrdfDescription& urdf,
                        const std::string& path) {
  std::string first = mujoco_message.substr(0, mujoco_message.find('\n'));
  if (first.rfind("Error: ", 0) == 0) first = first.substr(7);
  const std::string key = "Element name '";
  const auto at = mujoco_message.find(key);
  if (at != std::string::npos) {
    const auto end = mujoco_message.find('\'', at + key.size());
    const std::string name = mujoco_message.substr(at + key.size(), end - at - key.size());
    for (const auto& link : urdf.links)
      if (link.name == name) {
        if (first.find("depth limit exceeded") != std::string::npos) {
          int bodies = 1;  // the link's chain of bodies down from the world
          for (int i = link.parent; i >= 0; i = urdf.links[static_cast<std::size_t>(i)].parent)
            bodies += urdf.links[static_cast<std::size_t>(i)].name != "world";
          first += " (the link is body " + std::to_string(bodies) +
                   " of a chain from the world; MuJoCo, the model backend, compiles shorter chains only)";
        }
        return "URDF '" + path + "': line " + std::to_string(link.line) + ": link '" + name + "': " + first;
      }
  }
  return "URDF '" + path + "': " + first;
}

// Separates the files of one MJCF text (compileMjcfText): the line "<!-- mot file: NAME -->" starts file NAME.
constexpr const char* kFileMarker = "<!-- mot file: ";

class MjcfWriter {
 public:
  /// `urdf_path` resolves the meshes of a physics scene (relative paths, package://).
  MjcfWriter(const detail::UrdfDescription& urdf, const LoadOptions& options, const std::string& origin,
             const PhysicsMjcf* physics = nullptr, std::string urdf_path = "")
      : urdf_(urdf), options_(options), origin_(origin), physics_(physics), urdf_path_(std::move(urdf_path)),
        merged_(detail::mergeInertia(urdf, options.floating_base, origin)) {
    out_ << std::setprecision(17);
    if (physics_)
      for (const auto& [link, xml] : physics_->body_xml) {
        (void)xml;
        bool found = false;
        for (const auto& l : urdf_.links) found = found || l.name == link;
        if (!found) throw std::invalid_argument("URDF " + origin_ + ": no link '" + link + "' to attach geometry to");
      }
  }

  int skippedMeshes() const { return skipped_meshes_; }
  /// What the model accepted with a warning: bounded inertias, mimic joints kept independent.
  std::vector<std::string> warnings() const {
    std::vector<std::string> out = merged_.bounded;
    for (const auto& link : urdf_.links)
      if (!link.mimic_joint.empty())
        out.push_back("URDF " + origin_ + ": line " + std::to_string(link.joint_line) + ": joint '" + link.joint_name +
                      "' mimics '" + link.mimic_joint + "': MoT keeps it an independent degree of freedom (the "
                      "coupling q = " + number(link.mimic_multiplier) + " q(" + link.mimic_joint + ") + " +
                      number(link.mimic_offset) + " is not enforced)");
    return out;
  }

  std::string write() {
    out_ << "<mujoco model=\"" << xmlEscape(urdf_.name) << "\">\n"
         << "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         << "  <option gravity=\"0 0 -9.81\"/>\n";
    if (physics_) out_ << physics_->head_xml;
    // The bodies first: their mesh geoms name the assets, which MJCF wants before the worldbody.
    std::ostringstream head;
    head.swap(out_);
    out_ << std::setprecision(17);
    const detail::UrdfLink& root = urdf_.links[0];
    if (root.name == "world") {
      // The URDF's "world" link is MuJoCo's world body; its children hang from it.
      if (options_.floating_base && root.children.size() != 1)
        throw std::invalid_argument("URDF " + origin_ + ": floating_base needs exactly one link attached to 'world'");
      for (int child : root.children) writeBody(child, 2, options_.floating_base, 1);
    } else {
      writeBody(0, 2, options_.floating_base, 1);
    }
    const std::string bodies = out_.str();
    out_.swap(head);
    if (!assets_.str().empty()) out_ << "  <asset>\n" << assets_.str() << "  </asset>\n";
    out_ << "  <worldbody>\n" << bodies;
    if (physics_) out_ << physics_->worldbody_xml;
    out_ << "  </worldbody>\n";
    if (physics_) out_ << physics_->tail_xml;
    out_ << "</mujoco>\n";
    for (const auto& [name, text] : files_) out_ << kFileMarker << name << " -->\n" << text;
    return out_.str();
  }

 private:
  // `depth`: 1 for a body of the world, one more for each body below. The recursion is one level per body of
  // a chain (up to MuJoCo's 1023): its frames hold only indices, the work is in helpers that return before
  // the next level (a sanitizer build's frames are ten times larger: 8 MB of stack were not enough inline).
  void writeBody(int index, int indent, bool add_free_joint, int depth) {
    openBody(index, indent, add_free_joint);
    for (int child : urdf_.links[static_cast<std::size_t>(index)].children) writeChild(child, indent + 2, depth + 1);
    closeBody(indent);
  }

  [[gnu::noinline]] void closeBody(int indent) {
    out_ << std::string(static_cast<std::size_t>(indent), ' ') << "</body>\n";
  }

  // The body's element, inertial, joint and geoms, up to its children.
  [[gnu::noinline]] void openBody(int index, int indent, bool add_free_joint) {
    const detail::UrdfLink& link = urdf_.links[static_cast<std::size_t>(index)];
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    const Eigen::Vector3d p = link.parent_T_joint.translation();
    const Eigen::Quaterniond r(link.parent_T_joint.linear());
    out_ << pad << "<body name=\"" << xmlEscape(link.name) << "\" pos=\"" << p.x() << ' ' << p.y() << ' ' << p.z()
         << "\" quat=\"" << r.w() << ' ' << r.x() << ' ' << r.y() << ' ' << r.z() << "\">\n";
    // The link's body carries the merged inertial of the fixed-joint links it hosts (urdf_inertia.h).
    if (const detail::BodyInertia& b = merged_.body[static_cast<std::size_t>(index)]; b.mass > 0) {
      const Eigen::Matrix3d& I = b.inertia;
      out_ << pad << "  <inertial pos=\"" << b.com.x() << ' ' << b.com.y() << ' ' << b.com.z() << "\" mass=\"" << b.mass
           << "\" fullinertia=\"" << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2)
           << ' ' << I(1, 2) << "\"/>\n";
    }
    const bool is_top = detail::attachedToWorld(urdf_, link);
    const std::string joint = xmlEscape(link.joint_name);
    switch (link.joint_type) {
      case detail::JointType::Fixed:
        if (add_free_joint) out_ << pad << "  <freejoint name=\"" << (joint.empty() ? "floating_base" : joint) << "\"/>\n";
        break;
      case detail::JointType::Floating:
        if (!is_top)
          throw std::invalid_argument("URDF " + origin_ + ": floating joint '" + link.joint_name +
                                      "' must attach a link to the root; MoT supports one floating base");
        out_ << pad << "  <freejoint name=\"" << joint << "\"/>\n";
        break;
      case detail::JointType::Revolute:
      case detail::JointType::Continuous:
      case detail::JointType::Prismatic: {
        if (add_free_joint)
          throw std::invalid_argument("URDF " + origin_ + ": floating_base requested but the root link '" + link.name +
                                      "' is attached by a moving joint");
        const char* type = link.joint_type == detail::JointType::Prismatic ? "slide" : "hinge";
        out_ << pad << "  <joint name=\"" << joint << "\" type=\"" << type << "\" axis=\"" << link.axis.x() << ' '
             << link.axis.y() << ' ' << link.axis.z() << "\"";
        // The control model reads the limits from the URDF itself (build()); the physics enforces them.
        if (physics_ && physics_->joint_limits && link.has_limits && link.joint_type != detail::JointType::Continuous &&
            link.lower < link.upper)
          out_ << " limited=\"true\" range=\"" << link.lower << ' ' << link.upper << "\"";
        else
          out_ << " limited=\"false\"";
        if (physics_ && physics_->joint_dynamics) {
          if (link.damping > 0) out_ << " damping=\"" << link.damping << "\"";
          if (link.friction > 0) out_ << " frictionloss=\"" << link.friction << "\"";
        }
        if (physics_ && physics_->armature > 0) out_ << " armature=\"" << physics_->armature << "\"";
        out_ << "/>\n";
        break;
      }
    }
    if (physics_) writeGeoms(link, pad + "  ");
  }

  // MuJoCo's XML reader (tinyxml2) refuses elements nested about 500 deep, so a long chain goes on in an
  // included file every kBodiesPerFile bodies: each file stays shallow, and MuJoCo joins them into one tree.
  void writeChild(int index, int indent, int depth) {
    if (depth % kBodiesPerFile != 0) return writeBody(index, indent, false, depth);
    writeIncluded(index, indent, depth);
  }

  [[gnu::noinline]] void writeIncluded(int index, int indent, int depth) {
    const std::string name = "mot_bodies_" + std::to_string(files_.size()) + ".xml";
    const std::size_t slot = files_.size();
    files_.emplace_back(name, "");
    out_ << std::string(static_cast<std::size_t>(indent), ' ') << "<include file=\"" << name << "\"/>\n";
    std::ostringstream file;
    file << std::setprecision(17);
    file.swap(out_);  // out_ writes the included file now; `file` keeps what was written so far
    out_ << "<mujoco>\n";
    writeBody(index, 2, false, depth);
    out_ << "</mujoco>\n";
    files_[slot].second = out_.str();
    out_.swap(file);
  }

  void writeGeoms(const detail::UrdfLink& link, const std::string& pad) {
    using Type = detail::CollisionShape::Type;
    if (physics_->collision_geometry) {
      int k = 0;
      for (const auto& shape : link.collisions) {
        std::string mesh;
        if (shape.type == Type::Mesh && (mesh = meshAsset(link, shape)).empty()) {
          ++skipped_meshes_;
          continue;
        }
        const Eigen::Vector3d p = shape.link_T_shape.translation();
        const Eigen::Quaterniond r(shape.link_T_shape.linear());
        out_ << pad << "<geom name=\"" << xmlEscape(link.name) << "_collision_" << k++ << "\" type=\"";
        switch (shape.type) {
          case Type::Box: out_ << "box\" size=\"" << shape.size.x() / 2 << ' ' << shape.size.y() / 2 << ' ' << shape.size.z() / 2; break;
          case Type::Cylinder: out_ << "cylinder\" size=\"" << shape.size.x() << ' ' << shape.size.y() / 2; break;
          case Type::Capsule: out_ << "capsule\" size=\"" << shape.size.x() << ' ' << shape.size.y() / 2; break;
          case Type::Sphere: out_ << "sphere\" size=\"" << shape.size.x(); break;
          case Type::Mesh: out_ << "mesh\" mesh=\"" << mesh; break;
        }
        out_ << "\" pos=\"" << p.x() << ' ' << p.y() << ' ' << p.z() << "\" quat=\"" << r.w() << ' ' << r.x() << ' ' << r.y()
             << ' ' << r.z() << "\" contype=\"" << physics_->robot_contype << "\" conaffinity=\""
             << physics_->robot_conaffinity << "\" friction=\"" << physics_->friction[0] << ' ' << physics_->friction[1]
             << ' ' << physics_->friction[2] << "\"/>\n";
      }
    }
    if (auto it = physics_->body_xml.find(link.name); it != physics_->body_xml.end()) out_ << it->second;
  }

  // The asset of a mesh collision: its vertices (read by mot/collision/mesh.h, the URDF's scale applied) inline,
  // so every format assimp reads reaches MuJoCo, which collides with their convex hull. One asset per file and
  // scale. "" when the file is absent or its vertices span no volume (MuJoCo cannot hull them).
  std::string meshAsset(const detail::UrdfLink& link, const detail::CollisionShape& shape) {
    const std::string file = collision::resolveMeshPath(shape.mesh, urdf_path_);
    if (file.empty()) return "";
    std::ostringstream key;
    key << file << '|' << shape.size.x() << ' ' << shape.size.y() << ' ' << shape.size.z();
    if (auto it = mesh_assets_.find(key.str()); it != mesh_assets_.end()) return it->second;
    std::shared_ptr<const collision::TriangleMesh> mesh;
    try {
      mesh = collision::readMesh(file, shape.size);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("URDF " + origin_ + ": line " + std::to_string(link.line) + ": link '" + link.name +
                                  "': collision " + e.what());
    }
    Eigen::Vector3d lo = mesh->vertices.front(), hi = lo;
    for (const auto& v : mesh->vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    std::string name;
    if ((hi - lo).minCoeff() > 1e-6 && mesh->vertices.size() >= 4) {
      name = "mot_mesh_" + std::to_string(mesh_assets_.size());
      // inertia="convex": MuJoCo computes a mesh's volume even when, as here, no inertia comes from geoms;
      // the hull's is positive where an open or self-intersecting surface's may not be.
      assets_ << "    <mesh name=\"" << name << "\" inertia=\"convex\" vertex=\"" << std::setprecision(9);
      for (const auto& v : mesh->vertices) assets_ << v.x() << ' ' << v.y() << ' ' << v.z() << ' ';
      assets_ << "\"/>\n";
    }
    mesh_assets_[key.str()] = name;
    return name;
  }

  const detail::UrdfDescription& urdf_;
  const LoadOptions& options_;
  std::string origin_;
  const PhysicsMjcf* physics_ = nullptr;
  std::string urdf_path_;
  detail::MergedInertia merged_;
  int skipped_meshes_ = 0;
  std::ostringstream out_, assets_;
  std::map<std::string, std::string> mesh_assets_;  // file|scale → asset name ("" when skipped)
  std::vector<std::pair<std::string, std::string>> files_;  // the included files of a deep tree: name, text
  static constexpr int kBodiesPerFile = 200;
};

// MuJoCo's mju_mulInertVec (not part of its public API): 10-vector spatial inertia [Ixx Iyy Izz Ixy Ixz Iyz m·c m]
// times a motion vector [ω ; v], giving a momentum [angular ; linear].
void mulInertVec(double res[6], const double i[10], const double v[6]) {
  res[0] = i[0] * v[0] + i[3] * v[1] + i[4] * v[2] - i[8] * v[4] + i[7] * v[5];
  res[1] = i[3] * v[0] + i[1] * v[1] + i[5] * v[2] + i[8] * v[3] - i[6] * v[5];
  res[2] = i[4] * v[0] + i[5] * v[1] + i[2] * v[2] - i[7] * v[3] + i[6] * v[4];
  res[3] = i[8] * v[1] - i[7] * v[2] + i[9] * v[3];
  res[4] = i[6] * v[2] - i[8] * v[0] + i[9] * v[4];
  res[5] = i[7] * v[0] - i[6] * v[1] + i[9] * v[5];
}

// Opens `path` for reading, or throws naming it (missing, or unreadable).
std::ifstream openOrThrow(const std::string& path, const char* what) {
  std::error_code no_file;  // not the throwing overload: a name too long for the system is a missing file too
  if (!std::filesystem::exists(path, no_file))
    throw std::invalid_argument(std::string(what) + " file '" + path + "' does not exist");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(std::string(what) + " file '" + path + "' cannot be read");
  return in;
}

std::string readFile(const std::string& path, const char* what) {
  std::ifstream in = openOrThrow(path, what);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

std::shared_ptr<MujocoModel> MujocoModel::fromUrdf(const std::string& path, const LoadOptions& options) {
  const std::string text = readFile(path, "URDF");
  const detail::UrdfDescription urdf = detail::readUrdfString(text, "'" + path + "'");
  MjcfWriter writer(urdf, options, "'" + path + "'");
  std::string mjcf = writer.write();
  std::string error;
  mjModel* m = compileMjcfText(mjcf, error);
  if (!m) throw std::invalid_argument(inUrdfTerms(error, urdf, path));
  auto model = std::shared_ptr<MujocoModel>(new MujocoModel(m, mjcf, options));
  for (const auto& w : writer.warnings()) model->addLoadWarning(w);
  // The SRDF's force-torque sensor joints are usually fixed joints: their child links are the sensor frames.
  std::vector<std::string> joints;
  for (const auto& link : urdf.links) joints.push_back(link.joint_name);
  auto slot = model->ft_sensors_.begin();
  for (const auto& joint : model->ft_pending_) {
    int i = -1;
    try {
      i = findNameOrThrow(joint, joints, "joint");
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("SRDF '" + options.srdf_path + "', group 'force_torque_sensors': " + e.what() +
                                  " (not in '" + path + "')");
    }
    slot = std::find(slot, model->ft_sensors_.end(), std::string());
    *slot = urdf.links[static_cast<std::size_t>(i)].name;
  }
  model->ft_pending_.clear();

  // Limits from the URDF, by joint name (MuJoCo keeps no velocity limits).
  for (const auto& link : urdf.links) {
    if (link.joint_type == detail::JointType::Fixed || link.joint_type == detail::JointType::Floating) continue;
    const int iq = model->jointIndexQ(link.joint_name), iv = model->jointIndexV(link.joint_name);
    if (link.has_limits) {
      if (link.joint_type != detail::JointType::Continuous && link.lower <= link.upper &&
          !(link.lower == 0 && link.upper == 0)) {
        model->q_min_[iq] = link.lower;
        model->q_max_[iq] = link.upper;
      }
      if (link.velocity > 0) model->v_max_[iv] = link.velocity;
      if (link.effort > 0) model->effort_max_[iv] = link.effort;
    }
    model->damping_[iv] = link.damping;
  }
  return model;
}

namespace {
void checkNoPendingSensors(const std::vector<std::string>& pending, const LoadOptions& options) {
  if (!pending.empty())
    throw std::invalid_argument("SRDF '" + options.srdf_path + "', group 'force_torque_sensors': joint '" +
                                pending.front() + "' is not a joint of the MJCF model (name the sensor's link instead)");
}
}  // namespace

std::shared_ptr<MujocoModel> MujocoModel::fromMjcf(const std::string& path, const LoadOptions& options) {
  openOrThrow(path, "MJCF");  // a missing or unreadable file, named as for a URDF
  auto model = std::shared_ptr<MujocoModel>(new MujocoModel(loadMjcfFile(path, options.base), "", options));
  checkNoPendingSensors(model->ft_pending_, options);
  return model;
}

std::shared_ptr<MujocoModel> MujocoModel::fromMjcfString(const std::string& xml, const LoadOptions& options) {
  auto model = fromMjcfText(xml, "<MJCF string>", "", options);
  checkNoPendingSensors(model->ft_pending_, options);
  return model;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

struct SpecDeleter {
  void operator()(mjSpec* spec) const { mj_deleteSpec(spec); }
};

}  // namespace

mjModel* compileMjcfText(const std::string& xml, std::string& error) {
  installHandlers();
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  // The document, then each file it includes after its marker line (see generatedMjcf).
  const char* name = "mot_model.xml";
  std::string_view rest(xml), file_name(name);
  while (!rest.empty()) {
    const std::size_t next = rest.find(kFileMarker, 1);
    const std::string_view text = rest.substr(0, next);
    if (mj_addBufferVFS(vfs.get(), std::string(file_name).c_str(), text.data(), static_cast<int>(text.size())) != 0)
      throw std::runtime_error("MuJoCo: cannot create a virtual file for the model");
    if (next == std::string_view::npos) break;
    rest = rest.substr(next + std::strlen(kFileMarker));
    const std::size_t end = rest.find(" -->\n");
    if (end == std::string_view::npos) throw std::invalid_argument("MJCF text: an unterminated file marker");
    file_name = rest.substr(0, end);
    rest = rest.substr(end + 5);
  }
  char buffer[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), buffer, sizeof(buffer));
  if (!m) error = buffer;
  return m;
}

mjModel* loadMjcfText(const std::string& xml, const std::string& origin) {
  std::string error;
  mjModel* m = compileMjcfText(xml, error);
  if (!m) throw std::invalid_argument("cannot load model " + origin + ": " + error);
  return m;
}

namespace {

std::string specName(mjsElement* e) {
  const mjString* n = mjs_getName(e);
  return n ? mjs_getString(n) : std::string();
}

bool hasFreeJoint(mjsBody* body) {
  for (mjsElement* j = mjs_firstChild(body, mjOBJ_JOINT, 0); j; j = mjs_nextChild(body, j, 0))
    if (mjs_asJoint(j)->type == mjJNT_FREE) return true;
  return false;
}

// The robot of an MJCF scene: the base body's tree (its free joint the floating base) and the bodies welded or
// jointed to the world that are not world objects. World objects, left out: mocap bodies and every other
// top-level body with a free joint (a loose box beside the robot).
void keepTheRobot(mjSpec* spec, const std::string& path, const std::string& base) {
  mjsBody* world = mjs_findBody(spec, "world");
  std::vector<mjsBody*> top;
  for (mjsElement* e = mjs_firstChild(world, mjOBJ_BODY, 0); e; e = mjs_nextChild(world, e, 0)) top.push_back(mjs_asBody(e));
  mjsBody* robot = nullptr;
  std::vector<std::string> free_names;
  for (mjsBody* b : top)
    if (hasFreeJoint(b)) {
      free_names.push_back(specName(b->element));
      if (!robot && (base.empty() || free_names.back() == base)) robot = b;
    }
  if (!base.empty() && !robot) {
    std::vector<std::string> names;
    for (mjsBody* b : top) names.push_back(specName(b->element));
    throw std::invalid_argument("MJCF '" + path + "': base: " +
                                unknownNameMessage(base, free_names.empty() ? names : free_names, "free-floating body"));
  }
  for (mjsBody* b : top)
    if ((b != robot && hasFreeJoint(b)) || b->mocap)
      if (mjs_delete(spec, b->element) != 0)
        throw std::invalid_argument("MJCF '" + path + "': cannot leave out the world object '" + specName(b->element) + "'");
}

}  // namespace

mjSpec* loadMjcfSpec(const std::string& path, const std::string& base) {
  installHandlers();
  char error[1024] = "";
  // From the file itself, not its text: MuJoCo resolves meshdir, texturedir and <include> against its folder.
  std::unique_ptr<mjSpec, SpecDeleter> spec(mj_parseXML(path.c_str(), nullptr, error, sizeof(error)));
  if (!spec) throw std::invalid_argument("cannot load MJCF '" + path + "': " + error);
  keepTheRobot(spec.get(), path, base);
  return spec.release();
}

mjModel* loadMjcfFile(const std::string& path, const std::string& base) {
  std::unique_ptr<mjSpec, SpecDeleter> spec(loadMjcfSpec(path, base));
  mjModel* m = mj_compile(spec.get(), nullptr);
  if (!m) throw std::invalid_argument("cannot load MJCF '" + path + "': " + mjs_getError(spec.get()));
  return m;
}

std::string urdfToPhysicsMjcf(const std::string& path, const LoadOptions& options, const PhysicsMjcf& physics,
                              int* skipped_meshes) {
  const std::string text = readFile(path, "URDF");
  const detail::UrdfDescription urdf = detail::readUrdfString(text, "'" + path + "'");
  MjcfWriter writer(urdf, options, "'" + path + "'", &physics, path);
  std::string xml = writer.write();
  if (skipped_meshes) *skipped_meshes = writer.skippedMeshes();
  return xml;
}

std::shared_ptr<MujocoModel> MujocoModel::fromMjcfText(const std::string& xml, const std::string& origin,
                                                       std::string generated, const LoadOptions& options) {
  mjModel* m = loadMjcfText(xml, origin);
  return std::shared_ptr<MujocoModel>(new MujocoModel(m, std::move(generated), options));
}

MujocoModel::MujocoModel(mjModel* m, std::string mjcf, const LoadOptions& options) : m_(m), mjcf_(std::move(mjcf)) {
  d_ = mj_makeData(m_);
  try {
    if (!d_) throw std::runtime_error("MuJoCo: cannot allocate mjData");
    build(options);
  } catch (...) {
    if (d_) mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }
}

void MujocoModel::build(const LoadOptions& options) {
  std::vector<std::string> links, joints;
  std::vector<int> qidx, vidx;
  for (int b = 0; b < m_->nbody; ++b) {
    const char* n = mj_id2name(m_, mjOBJ_BODY, b);
    links.emplace_back(n ? n : ("body" + std::to_string(b)));
  }
  m_nbody_ = m_->nbody;
  for (int s = 0; s < m_->nsite; ++s) {  // named sites are frames too (an MJCF's feet and palms)
    const char* n = mj_id2name(m_, mjOBJ_SITE, s);
    if (!n || !*n || std::find(links.begin(), links.end(), n) != links.end()) continue;
    links.emplace_back(n);
    site_body_.push_back(m_->site_bodyid[s]);
    site_id_.push_back(s);
  }
  bool floating = false;
  for (int j = 0; j < m_->njnt; ++j) {
    const char* n = mj_id2name(m_, mjOBJ_JOINT, j);
    joints.emplace_back(n ? n : ("joint" + std::to_string(j)));
    qidx.push_back(m_->jnt_qposadr[j]);
    vidx.push_back(m_->jnt_dofadr[j]);
    if (m_->jnt_type[j] == mjJNT_FREE) {
      if (j != 0) {
        const char* body = mj_id2name(m_, mjOBJ_BODY, m_->jnt_bodyid[j]);
        throw std::invalid_argument("body '" + std::string(body ? body : "body" + std::to_string(m_->jnt_bodyid[j])) +
                                    "' has a free joint inside the robot: MoT supports one floating base, the free "
                                    "joint of the robot's base body (free bodies beside the robot are world objects)");
      }
      floating = true;
    }
  }
  double mass = 0;
  for (int b = 0; b < m_->nbody; ++b) mass += m_->body_mass[b];
  initialize(m_->names ? std::string(m_->names) : "", floating, m_->nq, m_->nv, std::move(links), std::move(joints),
             std::move(qidx), std::move(vidx), mass, Eigen::Vector3d(m_->opt.gravity[0], m_->opt.gravity[1], m_->opt.gravity[2]));
  // MJCF limits and damping (a URDF's are set by fromUrdf, whose MJCF has neither); the floating base carries
  // no actuator.
  for (int i = 0; i < m_->nv; ++i) damping_[i] = m_->dof_damping[i];
  // Effort limits: the joint's actuatorfrcrange, and what its actuators can give (forcerange, or a motor's
  // ctrlrange times its gain), times the gear.
  for (int j = 0; j < m_->njnt; ++j)
    if (m_->jnt_actfrclimited[j] && (m_->jnt_type[j] == mjJNT_HINGE || m_->jnt_type[j] == mjJNT_SLIDE))
      effort_max_[m_->jnt_dofadr[j]] = std::max(std::abs(m_->jnt_actfrcrange[2 * j]), std::abs(m_->jnt_actfrcrange[2 * j + 1]));
  for (int a = 0; a < m_->nu; ++a) {
    if (m_->actuator_trntype[a] != mjTRN_JOINT) continue;
    const int j = m_->actuator_trnid[2 * a];
    if (m_->jnt_type[j] != mjJNT_HINGE && m_->jnt_type[j] != mjJNT_SLIDE) continue;
    double force = std::numeric_limits<double>::infinity();
    if (m_->actuator_forcelimited[a])
      force = std::max(std::abs(m_->actuator_forcerange[2 * a]), std::abs(m_->actuator_forcerange[2 * a + 1]));
    else if (m_->actuator_ctrllimited[a] && m_->actuator_gaintype[a] == mjGAIN_FIXED && m_->actuator_biastype[a] == mjBIAS_NONE)
      force = std::abs(m_->actuator_gainprm[mjNGAIN * a]) *
              std::max(std::abs(m_->actuator_ctrlrange[2 * a]), std::abs(m_->actuator_ctrlrange[2 * a + 1]));
    const double effort = force * std::abs(m_->actuator_gear[6 * a]);
    double& limit = effort_max_[m_->jnt_dofadr[j]];
    if (std::isfinite(effort) && effort > 0) limit = std::isfinite(limit) ? std::min(limit, effort) : effort;
  }
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] == mjJNT_FREE) {
      effort_max_.segment<6>(m_->jnt_dofadr[j]).setZero();
    } else if (m_->jnt_limited[j] && (m_->jnt_type[j] == mjJNT_HINGE || m_->jnt_type[j] == mjJNT_SLIDE)) {
      q_min_[m_->jnt_qposadr[j]] = m_->jnt_range[2 * j];
      q_max_[m_->jnt_qposadr[j]] = m_->jnt_range[2 * j + 1];
    }
  }
  if (!options.srdf_path.empty()) {
    adoptSrdf(parseSrdfFile(options.srdf_path), options.srdf_path);
    if (const SrdfGroup* g = srdf_.findGroup("force_torque_sensors")) {
      for (const auto& joint : g->joints) {
        const int j = mj_name2id(m_, mjOBJ_JOINT, joint.c_str());
        if (j >= 0)
          ft_sensors_.push_back(linkNames()[static_cast<std::size_t>(m_->jnt_bodyid[j])]);
        else {
          ft_pending_.push_back(joint);  // a fixed joint: only the URDF knows its child link
          ft_sensors_.emplace_back();    // its place in the group's order, filled by fromUrdf
        }
      }
      for (const auto& l : g->links) ft_sensors_.push_back(l);
    }
  }
  jacp_.setZero(3, m_->nv);
  jacr_.setZero(3, m_->nv);
  mass_matrix_.setZero(m_->nv, m_->nv);
  cacc_.setZero(6, m_->nbody);
  bias_.setZero(m_->nv);
  // A valid state from the start: the neutral configuration, at rest.
  Eigen::VectorXd q0(m_->nq);
  doNeutral(q0);
  setJointPosition(q0);
  update();
}

std::unique_ptr<ModelInterface> MujocoModel::doClone() const {
  mjModel* m = mj_copyModel(nullptr, m_);
  if (!m) throw std::runtime_error("MuJoCo: cannot copy the model");
  // No SRDF here: ModelInterface::clone copies the parsed one (and the sensors fromUrdf resolved).
  return std::unique_ptr<MujocoModel>(new MujocoModel(m, mjcf_, LoadOptions{}));
}

MujocoModel::~MujocoModel() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

std::size_t MujocoModel::warningCount() { return g_warnings.load(); }

std::string MujocoModel::lastWarning() {
  std::lock_guard<std::mutex> lock(g_warning_mutex);
  return g_last_warning;
}

void MujocoModel::doUpdate() {
  Eigen::Map<Eigen::VectorXd>(d_->qpos, m_->nq) = getJointPosition();
  Eigen::Map<Eigen::VectorXd>(d_->qvel, m_->nv) = getJointVelocity();
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  velocity_done_ = crb_done_ = bias_done_ = false;
}

void MujocoModel::ensureVelocityPass() const {
  if (velocity_done_) return;
  mj_comVel(m_, d_);
  // c-frame accelerations at zero joint acceleration and without gravity (as mj_rne, minus gravity and q̈).
  cacc_.col(0).setZero();
  for (int b = 1; b < m_->nbody; ++b) {
    cacc_.col(b) = cacc_.col(m_->body_parentid[b]);
    for (int k = 0; k < m_->body_dofnum[b]; ++k) {
      const int dof = m_->body_dofadr[b] + k;
      cacc_.col(b) += Eigen::Map<const Vector6d>(d_->cdof_dot + 6 * dof) * d_->qvel[dof];
    }
  }
  velocity_done_ = true;
}

void MujocoModel::ensureCompositeInertia() const {
  if (crb_done_) return;
  mj_crb(m_, d_);
  crb_done_ = true;
}

Vector6d MujocoModel::pointAcceleration(int body, const double* point) const {
  using V3 = Eigen::Vector3d;
  const V3 r = Eigen::Map<const V3>(point) - Eigen::Map<const V3>(d_->subtree_com + 3 * m_->body_rootid[body]);
  const V3 omega = Eigen::Map<const V3>(d_->cvel + 6 * body);
  const V3 v = Eigen::Map<const V3>(d_->cvel + 6 * body + 3) + omega.cross(r);
  const V3 alpha = cacc_.col(body).head<3>();
  Vector6d out;
  out.head<3>() = cacc_.col(body).tail<3>() + alpha.cross(r) + omega.cross(v);
  out.tail<3>() = alpha;
  return out;
}

const double* MujocoModel::framePos(int link) const {
  return link < m_nbody_ ? d_->xpos + 3 * link : d_->site_xpos + 3 * site_id_[static_cast<std::size_t>(link - m_nbody_)];
}

const double* MujocoModel::frameMat(int link) const {
  return link < m_nbody_ ? d_->xmat + 9 * link : d_->site_xmat + 9 * site_id_[static_cast<std::size_t>(link - m_nbody_)];
}

void MujocoModel::doPose(int link, Eigen::Isometry3d& world_T_link) const {
  world_T_link.setIdentity();
  world_T_link.translation() = Eigen::Map<const Eigen::Vector3d>(framePos(link));
  world_T_link.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(frameMat(link));
}

void MujocoModel::doPointJacobian(int link, const Eigen::Vector3d& point_world, Eigen::Ref<Eigen::MatrixXd> J) const {
  mj_jac(m_, d_, jacp_.data(), jacr_.data(), point_world.data(), frameBody(link));
  J.topRows<3>() = jacp_;
  J.bottomRows<3>() = jacr_;
}

void MujocoModel::doJdotTimesV(int link, Eigen::Ref<Vector6d> jdot_v) const {
  ensureVelocityPass();
  jdot_v = pointAcceleration(frameBody(link), framePos(link));
}

void MujocoModel::doCOM(Eigen::Ref<Eigen::Vector3d> com) const { com = Eigen::Map<const Eigen::Vector3d>(d_->subtree_com); }

// Column j from the dof's motion alone, O(nv) (mj_jacSubtreeCom sums a point Jacobian per body, O(nbody·nv),
// a third of the squat stack's update): dof j moves its body's subtree rigidly, so it moves the whole
// CoM as m_subtree/m times the velocity of the subtree's CoM point, v + ω × (c_subtree − o). cdof is
// [ω; v] about o, the subtree CoM of the dof's tree root (mj_comPos).
void MujocoModel::doCOMJacobian(Eigen::Ref<Eigen::MatrixXd> J) const {
  using V3 = Eigen::Vector3d;
  const double total = m_->body_subtreemass[0];
  for (int dof = 0; dof < m_->nv; ++dof) {
    const int body = m_->dof_bodyid[dof];
    const double share = total > 0.0 ? m_->body_subtreemass[body] / total : 0.0;
    const V3 w = Eigen::Map<const V3>(d_->cdof + 6 * dof);
    const V3 v = Eigen::Map<const V3>(d_->cdof + 6 * dof + 3);
    const V3 r = Eigen::Map<const V3>(d_->subtree_com + 3 * body) -
                 Eigen::Map<const V3>(d_->subtree_com + 3 * m_->body_rootid[body]);
    J.col(dof) = share * (v + w.cross(r));
  }
}

void MujocoModel::doCOMJdotTimesV(Eigen::Ref<Eigen::Vector3d> jdot_v) const {
  ensureVelocityPass();
  jdot_v.setZero();
  for (int b = 1; b < m_->nbody; ++b)
    if (m_->body_mass[b] > 0) jdot_v += m_->body_mass[b] * pointAcceleration(b, d_->xipos + 3 * b).head<3>();
  jdot_v /= getMass();
}

void MujocoModel::doInertiaMatrix(Eigen::Ref<Eigen::MatrixXd> M) const {
  ensureCompositeInertia();
  mj_fullM(m_, d_, mass_matrix_.data());
  M = mass_matrix_;
}

void MujocoModel::doNonlinearTerms(Eigen::Ref<Eigen::VectorXd> h) const {
  if (!bias_done_) {
    ensureVelocityPass();
    mj_rne(m_, d_, 0, bias_.data());
    bias_done_ = true;
  }
  h = bias_;
}

void MujocoModel::doCentroidalMomentumMatrix(Eigen::Ref<Eigen::MatrixXd> A) const {
  // Column j: the composite inertia of the subtree that dof j moves, times the dof's motion axis (both
  // about the c-frame point of its tree), then the angular part moved to the CoM: k_c = k_o + (o − c) × p.
  ensureCompositeInertia();
  const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d_->subtree_com);
  for (int dof = 0; dof < m_->nv; ++dof) {
    const int body = m_->dof_bodyid[dof];
    double h[6];
    mulInertVec(h, d_->crb + 10 * body, d_->cdof + 6 * dof);
    const Eigen::Vector3d p(h[3], h[4], h[5]);
    const Eigen::Vector3d o = Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * m_->body_rootid[body]);
    A.col(dof).head<3>() = p;
    A.col(dof).tail<3>() = Eigen::Vector3d(h[0], h[1], h[2]) + (o - c).cross(p);
  }
}

void MujocoModel::doNeutral(Eigen::Ref<Eigen::VectorXd> q) const { q = Eigen::Map<const Eigen::VectorXd>(m_->qpos0, m_->nq); }

void MujocoModel::doIntegrate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                              double dt, Eigen::Ref<Eigen::VectorXd> q_out) const {
  q_out = q;
  mj_integratePos(m_, q_out.data(), v.data(), dt);
  for (int j = 0; j < m_->njnt; ++j) {
    if (m_->jnt_type[j] == mjJNT_FREE) q_out.segment<4>(m_->jnt_qposadr[j] + 3).normalize();
    if (m_->jnt_type[j] == mjJNT_BALL) q_out.segment<4>(m_->jnt_qposadr[j]).normalize();
  }
}

void MujocoModel::doDifference(const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Ref<const Eigen::VectorXd>& q0,
                               Eigen::Ref<Eigen::VectorXd> v_out) const {
  mj_differentiatePos(m_, v_out.data(), 1.0, q0.data(), q1.data());
}

}  // namespace mot::model::mujoco

namespace mot::model {

std::shared_ptr<ModelInterface> loadModel(const std::string& path, const LoadOptions& options) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".xml" || ext == ".mjcf") return mujoco::MujocoModel::fromMjcf(path, options);
  return mujoco::MujocoModel::fromUrdf(path, options);
}

}  // namespace mot::model

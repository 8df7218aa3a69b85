#include "urdf_description.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mot::model::detail {

namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << pose.position.x, pose.position.y, pose.position.z;
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

JointType toJointType(const urdf::Joint& joint, const std::string& origin) {
  switch (joint.type) {
    case urdf::Joint::FIXED: return JointType::Fixed;
    case urdf::Joint::REVOLUTE: return JointType::Revolute;
    case urdf::Joint::CONTINUOUS: return JointType::Continuous;
    case urdf::Joint::PRISMATIC: return JointType::Prismatic;
    case urdf::Joint::FLOATING: return JointType::Floating;
    default:
      throw std::invalid_argument("URDF " + origin + ": joint '" + joint.name +
                                  "' has a type MoT does not support (planar or unknown)");
  }
}

// Numbers of an attribute ("0.1 0.2 0.3"); throws naming the element's line. The text is data: it is
// never handed to a printf-style function.
std::vector<double> numbers(const tinyxml2::XMLElement* e, const char* attribute, std::size_t count,
                            const std::string& origin, const std::string& link) {
  std::vector<double> out;
  const char* text = e->Attribute(attribute);
  if (!text) {
    if (count == 3 && (std::string(attribute) == "xyz" || std::string(attribute) == "rpy")) return {0, 0, 0};
    throw std::invalid_argument("URDF " + origin + ": line " + std::to_string(e->GetLineNum()) + ": <" + e->Name() +
                                "> of link '" + link + "' needs attribute '" + attribute + "'");
  }
  std::istringstream in(text);
  double x;
  while (in >> x) out.push_back(x);
  if (!in.eof() || out.size() != count) {
    throw std::invalid_argument("URDF " + origin + ": line " + std::to_string(e->GetLineNum()) + ": attribute '" +
                                attribute + "' of <" + e->Name() + "> in link '" + link + "' must be " +
                                std::to_string(count) + " numbers, got '" + text + "'");
  }
  return out;
}

// <collision> primitives of one link (tinyxml2, before urdfdom: urdfdom needs meshes to exist only for
// visuals, but MoT parses collisions itself so that line numbers reach the messages).
std::vector<CollisionShape> readCollisions(const tinyxml2::XMLElement* link, const std::string& origin) {
  std::vector<CollisionShape> out;
  const std::string name = link->Attribute("name") ? link->Attribute("name") : "";
  for (auto* c = link->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) {
    CollisionShape shape;
    if (const auto* o = c->FirstChildElement("origin")) {
      const auto xyz = numbers(o, "xyz", 3, origin, name), rpy = numbers(o, "rpy", 3, origin, name);
      shape.link_T_shape.translation() << xyz[0], xyz[1], xyz[2];
      // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z: R = Rz Ry Rx.
      shape.link_T_shape.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                        .toRotationMatrix();
    }
    const auto* g = c->FirstChildElement("geometry");
    if (!g) continue;
    if (const auto* e = g->FirstChildElement("box")) {
      shape.type = CollisionShape::Type::Box;
      const auto v = numbers(e, "size", 3, origin, name);
      shape.size = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (const auto* e = g->FirstChildElement("cylinder")) {
      // The numbers are read before they are assigned: an Eigen comma initializer left unfinished by an
      // exception asserts in its destructor (fuzz_model found it: a cylinder without 'length').
      shape.type = CollisionShape::Type::Cylinder;
      const double radius = numbers(e, "radius", 1, origin, name)[0], length = numbers(e, "length", 1, origin, name)[0];
      shape.size = Eigen::Vector3d(radius, length, 0);
    } else if (const auto* e = g->FirstChildElement("capsule")) {
      shape.type = CollisionShape::Type::Capsule;
      const double radius = numbers(e, "radius", 1, origin, name)[0], length = numbers(e, "length", 1, origin, name)[0];
      shape.size = Eigen::Vector3d(radius, length, 0);
    } else if (const auto* e = g->FirstChildElement("sphere")) {
      shape.type = CollisionShape::Type::Sphere;
      shape.size = Eigen::Vector3d(numbers(e, "radius", 1, origin, name)[0], 0, 0);
    } else if (const auto* e = g->FirstChildElement("mesh")) {
      shape.type = CollisionShape::Type::Mesh;
      shape.mesh = e->Attribute("filename") ? e->Attribute("filename") : "";
      shape.size = e->Attribute("scale") ? Eigen::Vector3d(numbers(e, "scale", 3, origin, name).data()) : Eigen::Vector3d::Ones();
    } else {
      continue;
    }
    // A mesh's scale may be negative (a mirrored part: COMAN's right leg), never zero.
    if (shape.type == CollisionShape::Type::Mesh ? !(shape.size.allFinite() && (shape.size.array() != 0).all())
                                                 : !(shape.size.minCoeff() >= 0 && shape.size.allFinite()))
      throw std::invalid_argument("URDF " + origin + ": line " + std::to_string(g->GetLineNum()) + ": collision of link '" +
                                  name + "' has a negative or non-finite size");
    out.push_back(shape);
  }
  return out;
}

// urdfdom reports a malformed number through console_bridge with the file's text inside the FORMAT string of
// a printf-style call: a '%' in an attribute then reaches printf. So every attribute urdfdom reads as a
// number is checked here first, and a bad one is reported by MoT, naming the line.
void checkNumericAttributes(const tinyxml2::XMLElement* robot, const std::string& origin) {
  struct Numeric {
    const char* element;
    std::vector<const char*> attributes;
  };
  static const std::vector<Numeric> numeric = {
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"dynamics", {"damping", "friction"}},
      {"calibration", {"rising", "falling", "reference_position"}},
      {"safety_controller", {"soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"}},
      {"mimic", {"multiplier", "offset"}},
  };
  std::vector<const tinyxml2::XMLElement*> todo{robot};
  while (!todo.empty()) {
    const tinyxml2::XMLElement* e = todo.back();
    todo.pop_back();
    for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
    for (const auto& n : numeric) {
      if (std::string(e->Name()) != n.element) continue;
      for (const char* a : n.attributes) {
        const char* text = e->Attribute(a);
        if (!text) continue;
        std::istringstream in(text);
        double x;
        while (in >> x) {
        }
        if (!in.eof())
          throw std::invalid_argument("URDF " + origin + ": line " + std::to_string(e->GetLineNum()) + ": attribute '" +
                                      a + "' of <" + n.element + "> is not a number (or list of numbers): '" + text + "'");
      }
    }
  }
}

// A link's mass must be finite and >= 0, its inertia finite: checked here, before anything reads them (a
// negative mass would otherwise be dropped later, and the total mass come out wrong).
void checkInertial(const tinyxml2::XMLElement* link, const std::string& name, const std::string& origin) {
  const auto* inertial = link->FirstChildElement("inertial");
  if (!inertial) return;
  auto where = [&](const tinyxml2::XMLElement* e) {
    return "URDF " + origin + ": line " + std::to_string(e->GetLineNum()) + ": link '" + name + "'";
  };
  if (const auto* m = inertial->FirstChildElement("mass")) {
    const char* text = m->Attribute("value");
    const double mass = text ? std::strtod(text, nullptr) : 0.0;
    if (!text || !std::isfinite(mass) || mass < 0)
      throw std::invalid_argument(where(m) + " has mass '" + (text ? text : "") + "': a finite mass >= 0 is needed");
  }
  if (const auto* i = inertial->FirstChildElement("inertia"))
    for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
      const char* text = i->Attribute(a);
      if (text && !std::isfinite(std::strtod(text, nullptr)))
        throw std::invalid_argument(where(i) + ": inertia " + a + " = '" + text + "' is not finite");
    }
}


// The kinematic graph, from the XML, before urdfdom builds its tree (which loops on a cycle until memory
// runs out, and silently drops a detached one): every joint names a parent and a child link that exist
// and differ, a link is the child of at most one joint, exactly one link is no joint's child (the root),
// and every link reaches it.
void checkGraph(const tinyxml2::XMLElement* robot, const std::string& origin) {
  std::map<std::string, int> links;  // name → line
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
    if (const char* n = e->Attribute("name")) {
      if (!links.emplace(n, e->GetLineNum()).second)
        throw std::invalid_argument("URDF " + origin + ": line " + std::to_string(e->GetLineNum()) + ": link '" + n +
                                    "' is defined twice (first at line " + std::to_string(links[n]) + ")");
    }
  struct Edge {
    std::string joint, parent;
    int line;
  };
  std::map<std::string, Edge> parent_of;  // child link → its joint
  std::map<std::string, int> joints;
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const std::string where = "URDF " + origin + ": line " + std::to_string(e->GetLineNum()) + ": joint '" +
                              (e->Attribute("name") ? e->Attribute("name") : "") + "'";
    const char* name = e->Attribute("name");
    if (!name) throw std::invalid_argument(where + " has no name");
    if (!joints.emplace(name, e->GetLineNum()).second)
      throw std::invalid_argument(where + " is defined twice (first at line " + std::to_string(joints[name]) + ")");
    const auto* pe = e->FirstChildElement("parent");
    const auto* ce = e->FirstChildElement("child");
    const char* parent = pe ? pe->Attribute("link") : nullptr;
    const char* child = ce ? ce->Attribute("link") : nullptr;
    if (!parent || !child) throw std::invalid_argument(where + " needs <parent link=...> and <child link=...>");
    for (const char* l : {parent, child})
      if (!links.count(l)) throw std::invalid_argument(where + " names link '" + l + "', which is not defined");
    if (std::string(parent) == child)
      throw std::invalid_argument(where + " has link '" + parent + "' as both its parent and its child");
    if (auto it = parent_of.find(child); it != parent_of.end())
      throw std::invalid_argument(where + ": link '" + child + "' already has a parent, through joint '" + it->second.joint +
                                  "' (line " + std::to_string(it->second.line) + "): a link has one parent");
    parent_of.emplace(child, Edge{name, parent, e->GetLineNum()});
  }
  std::vector<std::string> roots;
  for (const auto& [name, line] : links)
    if (!parent_of.count(name)) roots.push_back(name);
  if (roots.size() > 1)
    throw std::invalid_argument("URDF " + origin + ": links '" + roots[0] + "' (line " + std::to_string(links[roots[0]]) +
                                ") and '" + roots[1] + "' (line " + std::to_string(links[roots[1]]) +
                                ") are both roots (no joint's child): a robot is one tree");
  // With one parent per link, a link that does not reach the root within |links| steps is on a cycle or
  // hangs from one. Each link is walked once (memo), so this is linear in the links.
  std::map<std::string, int> state;  // 1: on the current walk, 2: reaches the root
  for (const auto& [start, line] : links) {
    std::vector<std::string> walk;
    std::string at = start;
    while (true) {
      if (state[at] == 2) break;
      if (state[at] == 1) {
        std::string cycle = at;
        for (auto it = std::find(walk.begin(), walk.end(), at) + 1; it != walk.end(); ++it) cycle += " → " + *it;
        cycle += " → " + at;
        throw std::invalid_argument("URDF " + origin + ": the joints form a cycle (" + cycle + ", child → parent" +
                                    (roots.empty() ? "" : ", not connected to the root '" + roots[0] + "'") +
                                    "): a robot is one tree");
      }
      state[at] = 1;
      walk.push_back(at);
      const auto it = parent_of.find(at);
      if (it == parent_of.end()) break;  // the root
      at = it->second.parent;
    }
    for (const auto& l : walk) state[l] = 2;
  }
}
}  // namespace

UrdfDescription readUrdfString(const std::string& text, const std::string& origin) {
  // tinyxml2 first: it gives line numbers for malformed XML, and the file's joint order.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument("URDF " + origin + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) +
                                ": " + doc.ErrorStr());
  auto* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::invalid_argument("URDF " + origin + ": no <robot> element");
  std::map<std::string, int> joint_order;
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
    if (const char* n = e->Attribute("name")) joint_order.emplace(n, static_cast<int>(joint_order.size()));

  // Geometry is not needed for control: drop it before urdfdom sees it, so that missing meshes and
  // undefined materials neither stop the load nor fill the console. Collision primitives are kept for the
  // simulator (mot/sim).
  std::map<std::string, std::vector<CollisionShape>> collisions;
  std::map<std::string, int> link_line, joint_line;
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint"))
    if (const char* n = e->Attribute("name")) joint_line.emplace(n, e->GetLineNum());
  for (auto* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    if (const char* n = link->Attribute("name")) {
      collisions[n] = readCollisions(link, origin);
      link_line.emplace(n, link->GetLineNum());
      checkInertial(link, n, origin);
    }
    while (auto* e = link->FirstChildElement("visual")) link->DeleteChild(e);
    while (auto* e = link->FirstChildElement("collision")) link->DeleteChild(e);
  }
  checkNumericAttributes(robot, origin);
  checkGraph(robot, origin);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(printer.CStr());
  if (!urdf || !urdf->getRoot())
    throw std::invalid_argument("URDF " + origin + ": urdfdom could not parse the model (see its message above)");

  UrdfDescription out;
  out.name = urdf->getName();
  // Depth-first from the root, children in the file's joint order: q follows the file.
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
  };
  std::vector<Item> todo{{urdf->getRoot(), -1}};
  while (!todo.empty()) {
    const Item item = todo.back();
    todo.pop_back();
    UrdfLink link;
    link.name = item.link->name;
    link.parent = item.parent;
    if (auto it = link_line.find(link.name); it != link_line.end()) link.line = it->second;
    if (const auto& joint = item.link->parent_joint) {
      link.joint_name = joint->name;
      if (auto it = joint_line.find(joint->name); it != joint_line.end()) link.joint_line = it->second;
      link.joint_type = toJointType(*joint, origin);
      if (joint->dynamics) {
        link.damping = joint->dynamics->damping;
        link.friction = joint->dynamics->friction;
      }
      if (joint->mimic) {
        link.mimic_joint = joint->mimic->joint_name;
        link.mimic_multiplier = joint->mimic->multiplier;
        link.mimic_offset = joint->mimic->offset;
      }
      link.parent_T_joint = toIsometry(joint->parent_to_joint_origin_transform);
      link.axis << joint->axis.x, joint->axis.y, joint->axis.z;
      if (link.joint_type != JointType::Fixed && link.joint_type != JointType::Floating) {
        if (link.axis.norm() < 1e-12)
          throw std::invalid_argument("URDF " + origin + ": joint '" + joint->name + "' has a zero axis");
        link.axis.normalize();
      }
      if (joint->limits) {
        link.has_limits = true;
        link.lower = joint->limits->lower;
        link.upper = joint->limits->upper;
        link.velocity = joint->limits->velocity;
        link.effort = joint->limits->effort;
      }
    }
    if (const auto& inertial = item.link->inertial) {
      const Eigen::Isometry3d T = toIsometry(inertial->origin);
      Eigen::Matrix3d I;
      I << inertial->ixx, inertial->ixy, inertial->ixz, inertial->ixy, inertial->iyy, inertial->iyz, inertial->ixz,
          inertial->iyz, inertial->izz;
      link.mass = inertial->mass;
      link.com = T.translation();
      link.inertia = T.linear() * I * T.linear().transpose();
    }
    if (auto it = collisions.find(link.name); it != collisions.end()) link.collisions = it->second;
    const int index = static_cast<int>(out.links.size());
    if (item.parent >= 0) out.links[static_cast<std::size_t>(item.parent)].children.push_back(index);
    out.links.push_back(std::move(link));
    // push children in reverse file order so that the first joint in the file is visited first
    std::vector<urdf::LinkConstSharedPtr> children(item.link->child_links.begin(), item.link->child_links.end());
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return joint_order[a->parent_joint->name] > joint_order[b->parent_joint->name];
    });
    for (const auto& child : children) todo.push_back({child, index});
  }
  return out;
}

UrdfDescription readUrdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("URDF file '" + path + "' cannot be opened (missing or unreadable)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return readUrdfString(buffer.str(), "'" + path + "'");
}

}  // namespace mot::model::detail

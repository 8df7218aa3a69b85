#include "urdf_description.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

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
  // undefined materials neither stop the load nor fill the console.
  for (auto* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    while (auto* e = link->FirstChildElement("visual")) link->DeleteChild(e);
    while (auto* e = link->FirstChildElement("collision")) link->DeleteChild(e);
  }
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
    if (const auto& joint = item.link->parent_joint) {
      link.joint_name = joint->name;
      link.joint_type = toJointType(*joint, origin);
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

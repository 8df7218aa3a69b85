#include "mot/model/srdf.h"

#include <tinyxml2.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mot::model {

namespace {

std::string attr(const tinyxml2::XMLElement* e, const char* name, const std::string& origin) {
  const char* value = e->Attribute(name);
  if (!value)
    throw std::invalid_argument("SRDF " + origin + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() +
                                "> lacks attribute '" + name + "'");
  return value;
}

std::vector<double> parseNumbers(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::vector<double> values;
  double x;
  while (in >> x) values.push_back(x);
  if (!in.eof() || values.empty()) throw std::invalid_argument(where + ": value '" + text + "' is not a list of numbers");
  return values;
}

}  // namespace

const SrdfGroup* Srdf::findGroup(const std::string& name) const {
  for (const auto& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

Srdf parseSrdfString(const std::string& text, const std::string& origin) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument("SRDF " + origin + ": malformed XML at line " + std::to_string(doc.ErrorLineNum()) +
                                ": " + doc.ErrorStr());
  const auto* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::invalid_argument("SRDF " + origin + ": no <robot> element");
  Srdf srdf;
  if (const char* n = robot->Attribute("name")) srdf.robot_name = n;
  // An entry that lacks what it needs is skipped, named, as srdfdom does; attr() throws, skip() catches.
  auto skip = [&](const tinyxml2::XMLElement* e, const std::invalid_argument& why) {
    srdf.warnings.push_back(std::string(why.what()) + ": <" + e->Name() + "> skipped");
  };
  for (const auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    try {
      if (tag == "group") {
        SrdfGroup g;
        g.name = attr(e, "name", origin);
        g.line = e->GetLineNum();
        for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
          const std::string ctag = c->Name();
          try {
            if (ctag == "link") g.links.push_back(attr(c, "name", origin));
            else if (ctag == "joint") g.joints.push_back(attr(c, "name", origin));
            else if (ctag == "group") g.subgroups.push_back(attr(c, "name", origin));
            else if (ctag == "chain") g.chains.push_back({attr(c, "base_link", origin), attr(c, "tip_link", origin)});
          } catch (const std::invalid_argument& why) {
            skip(c, why);
          }
        }
        srdf.groups.push_back(std::move(g));
      } else if (tag == "group_state") {
        SrdfGroupState s;
        s.name = attr(e, "name", origin);
        s.group = attr(e, "group", origin);
        s.line = e->GetLineNum();
        for (const auto* c = e->FirstChildElement("joint"); c; c = c->NextSiblingElement("joint")) {
          try {
            s.joint_values.emplace_back(attr(c, "name", origin),
                                        parseNumbers(attr(c, "value", origin),
                                                     "SRDF " + origin + ":" + std::to_string(c->GetLineNum())));
          } catch (const std::invalid_argument& why) {
            skip(c, why);
          }
        }
        srdf.group_states.push_back(std::move(s));
      } else if (tag == "virtual_joint") {
        srdf.virtual_joints.push_back({attr(e, "name", origin), attr(e, "type", origin), attr(e, "parent_frame", origin),
                                       attr(e, "child_link", origin)});
      } else if (tag == "disable_collisions") {
        srdf.disabled_collisions.emplace_back(attr(e, "link1", origin), attr(e, "link2", origin));
      }
    } catch (const std::invalid_argument& why) {
      skip(e, why);
    }
  }
  return srdf;
}

Srdf parseSrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("SRDF file '" + path + "' cannot be opened");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseSrdfString(buffer.str(), path);
}

}  // namespace mot::model

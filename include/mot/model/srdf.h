#pragma once
// SRDF: the semantic description beside a URDF (groups, chains, named states, disabled collision pairs).
// Parsed with tinyxml2 (Debian has no srdfdom). Names are kept as written; they are checked against the
// URDF by the model that loads them.
#include <string>
#include <utility>
#include <vector>

namespace mot::model {

struct SrdfChain {
  std::string base_link, tip_link;
};

struct SrdfGroup {
  std::string name;
  std::vector<std::string> links, joints, subgroups;
  std::vector<SrdfChain> chains;
};

struct SrdfGroupState {
  std::string name, group;
  std::vector<std::pair<std::string, std::vector<double>>> joint_values;
};

struct SrdfVirtualJoint {
  std::string name, type, parent_frame, child_link;
};

struct Srdf {
  std::string robot_name;
  std::vector<SrdfGroup> groups;
  std::vector<SrdfGroupState> group_states;
  std::vector<SrdfVirtualJoint> virtual_joints;
  std::vector<std::pair<std::string, std::string>> disabled_collisions;

  /// The group of that name, or nullptr.
  const SrdfGroup* findGroup(const std::string& name) const;
};

/// Parses an SRDF file; throws std::invalid_argument naming the file (and line) when missing or malformed.
Srdf parseSrdfFile(const std::string& path);
/// Parses SRDF text; `origin` names it in error messages.
Srdf parseSrdfString(const std::string& text, const std::string& origin = "<string>");

}  // namespace mot::model

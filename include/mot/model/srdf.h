#pragma once
// SRDF: the semantic description beside a URDF (groups, chains, named states, disabled collision pairs).
// Parsed with tinyxml2 (Debian has no srdfdom), as leniently as srdfdom: malformed XML is an error, but an
// entry that lacks an attribute (a group_state without `group`) is skipped with a warning naming its line,
// and the rest of the file is kept. Names are kept as written; the model that loads them skips, with a
// warning, those its URDF lacks (srdfdom does the same).
#include <string>
#include <utility>
#include <vector>

namespace mot::model {

struct SrdfChain {
  std::string base_link, tip_link;
};

struct SrdfGroup {
  std::string name;
  int line = 0;  ///< of <group> in the file
  std::vector<std::string> links, joints, subgroups;
  std::vector<SrdfChain> chains;
};

struct SrdfGroupState {
  std::string name, group;
  int line = 0;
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
  /// What the parser skipped, one line each ("SRDF f:12: <group_state> lacks attribute 'group': <group_state>
  /// skipped"); the model that adopts the file reports them as load warnings.
  std::vector<std::string> warnings;

  /// The group of that name, or nullptr.
  const SrdfGroup* findGroup(const std::string& name) const;
};

/// Parses an SRDF file; throws std::invalid_argument naming the file (and line) when missing or malformed.
Srdf parseSrdfFile(const std::string& path);
/// Parses SRDF text; `origin` names it in error messages.
Srdf parseSrdfString(const std::string& text, const std::string& origin = "<string>");

}  // namespace mot::model

#pragma once
// Blocks: the named pieces of a problem's variable x that a task or constraint acts on.
//
// A problem's x is a layout of named blocks (mot/stack/layout.h), e.g. for inverse dynamics
//     x = [ qddot (nv) ; wrench:l_sole (6) ; wrench:r_sole (6) ].
// A task written on its own variables (an acceleration task on `qddot`, a friction cone on the wrenches)
// declares them here, in the order of its columns; the layout places its columns at those blocks'
// columns of x (TSID's `middleCols(offset, n) = task.matrix()`, OpenSoT's AffineHelper).
// Every velocity task and constraint declares x = [v (nv)], so that one cannot join an acceleration or a
// force problem unnoticed; a task that declares nothing (Constant, MinimumVelocity(n)) spans the whole x of
// whatever problem it is in.
#include <string>
#include <vector>

namespace mot {

struct Block {
  std::string name;  ///< "v", "qddot", "wrench:<link>", "tau", ...
  int size = 0;      ///< number of variables
};

/// Blocks in column order; their sizes add up to the task's n.
using Blocks = std::vector<Block>;

/// Block names used by MoT's own tasks (a user's own blocks may have any name).
inline constexpr const char* kVelocityBlock = "v";          ///< nv, the joint velocities
inline constexpr const char* kAccelerationBlock = "qddot";  ///< nv, the joint accelerations
inline std::string wrenchBlock(const std::string& link) { return "wrench:" + link; }  ///< 6 or 3 per contact

inline bool sameBlocks(const Blocks& a, const Blocks& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].size != b[i].size) return false;
  return true;
}

/// Throws std::invalid_argument unless every block has a name and a positive size and the sizes add up to
/// n (`owner`: "task 'com'", for the message).
void checkBlocks(const Blocks& blocks, int n, const std::string& owner);

/// "[qddot (35), wrench:l_sole (6)]", or "all of x" for none: for error messages.
inline std::string describeBlocks(const Blocks& blocks) {
  if (blocks.empty()) return "all of x";
  std::string s = "[";
  for (std::size_t i = 0; i < blocks.size(); ++i)
    s += (i ? ", " : "") + blocks[i].name + " (" + std::to_string(blocks[i].size) + ")";
  return s + "]";
}

}  // namespace mot

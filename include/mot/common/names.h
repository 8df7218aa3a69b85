#pragma once
// Name lookup with helpful failures: resolve a name once (constructor time), and when it is unknown
// throw a message naming it and suggesting the closest valid names (edit distance).
#include <string>
#include <string_view>
#include <vector>

namespace mot {

/// A link task's or constraint's name: `name`, or the link's when `name` is empty (the default of their
/// constructors, which take the model first and the name last).
inline std::string orLinkName(std::string name, std::string_view link) {
  return name.empty() ? std::string(link) : name;
}

/// Levenshtein distance between two strings (case-sensitive).
std::size_t editDistance(std::string_view a, std::string_view b);

/// Up to `count` names from `candidates`, closest to `name` first.
std::vector<std::string> closestNames(std::string_view name, const std::vector<std::string>& candidates,
                                      std::size_t count = 3);

/// "unknown <what> 'name'; did you mean 'a', 'b', 'c'?" (the closest of `candidates`; no question if none).
std::string unknownNameMessage(std::string_view name, const std::vector<std::string>& candidates, std::string_view what);

/// Index of `name` in `candidates`; throws std::invalid_argument
/// "unknown <what> 'name'; did you mean 'a', 'b', 'c'?" when absent.
int findNameOrThrow(std::string_view name, const std::vector<std::string>& candidates, std::string_view what);

}  // namespace mot

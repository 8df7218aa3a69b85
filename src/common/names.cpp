#include "mot/common/names.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace mot {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::vector<std::string> closestNames(std::string_view name, const std::vector<std::string>& candidates,
                                      std::size_t count) {
  std::vector<std::pair<std::size_t, const std::string*>> scored;
  scored.reserve(candidates.size());
  for (const auto& c : candidates) scored.emplace_back(editDistance(name, c), &c);
  std::stable_sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < count; ++i) out.push_back(*scored[i].second);
  return out;
}

std::string unknownNameMessage(std::string_view name, const std::vector<std::string>& candidates, std::string_view what) {
  std::string msg = "unknown " + std::string(what) + " '" + std::string(name) + "'";
  const auto close = closestNames(name, candidates);
  if (!close.empty()) {
    msg += "; did you mean ";
    for (std::size_t i = 0; i < close.size(); ++i) msg += (i ? ", '" : "'") + close[i] + "'";
    msg += "?";
  }
  return msg;
}

int findNameOrThrow(std::string_view name, const std::vector<std::string>& candidates, std::string_view what) {
  const auto it = std::find(candidates.begin(), candidates.end(), name);
  if (it != candidates.end()) return static_cast<int>(it - candidates.begin());
  throw std::invalid_argument(unknownNameMessage(name, candidates, what));
}

}  // namespace mot

#include "mot/constraints/velocity/self_collision.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "mot/common/warnings.h"

namespace mot::constraints::velocity {

SelfCollision::SelfCollision(model::ModelRef model, const collision::RobotGeometry& geometry,
                             const DamperOptions& options, std::vector<std::pair<int, int>> link_pairs,
                             std::vector<std::pair<int, int>> keep, bool keep_all, std::string name)
    : SelfCollision(name, model, build(name, model, geometry, options, std::move(link_pairs), keep, keep_all), options) {}

SelfCollision::SelfCollision(std::string name, model::ModelRef model, Built built, const DamperOptions& options)
    : CollisionDamper(std::move(name), model, std::move(built.setup), options),
      dropped_pairs_(std::move(built.dropped)),
      link_pairs_(built.link_pairs) {}

// The shapes of the links in the pairs, then every shape pair of each link pair, minus the link pairs closer
// than d_s at the model's current state.
SelfCollision::Built SelfCollision::build(const std::string& name, const model::ModelInterface& model,
                                          const collision::RobotGeometry& geometry, const DamperOptions& options,
                                          std::vector<std::pair<int, int>> link_pairs,
                                          const std::vector<std::pair<int, int>>& keep, bool keep_all) {
  checkDamperOptions(options, "SelfCollision '" + name + "'");
  if (link_pairs.empty()) link_pairs = geometry.selfCollisionPairs(model.srdf());
  const auto& links = geometry.links();
  std::vector<collision::Shape> shapes;
  std::vector<int> shape_link, first(links.size(), -1);
  for (const auto& [a, b] : link_pairs)
    for (const int l : {a, b}) {
      if (l < 0 || l >= static_cast<int>(links.size()))
        throw std::invalid_argument("SelfCollision '" + name + "': link pair index " + std::to_string(l) + " out of range");
      if (first[static_cast<std::size_t>(l)] >= 0) continue;
      first[static_cast<std::size_t>(l)] = static_cast<int>(shapes.size());
      for (const auto& s : links[static_cast<std::size_t>(l)].shapes) {
        shapes.push_back(s);
        shape_link.push_back(links[static_cast<std::size_t>(l)].link_id);
      }
    }
  Built built{Setup{collision::Collider(shapes), std::move(shape_link), {}}, {}, 0};
  for (const auto& [a, b] : link_pairs) {
    const auto &la = links[static_cast<std::size_t>(a)], &lb = links[static_cast<std::size_t>(b)];
    Eigen::Isometry3d Ta, Tb;
    model.getPose(la.link_id, Ta);
    model.getPose(lb.link_id, Tb);
    double closest = std::numeric_limits<double>::infinity();
    std::vector<Pair> these;
    for (std::size_t i = 0; i < la.shapes.size(); ++i)
      for (std::size_t j = 0; j < lb.shapes.size(); ++j) {
        const int sa = first[static_cast<std::size_t>(a)] + static_cast<int>(i);
        const int sb = first[static_cast<std::size_t>(b)] + static_cast<int>(j);
        closest = std::min(closest, built.setup.collider.distance(sa, Ta, sb, Tb).distance);
        these.push_back({sa, sb, la.link_id, lb.link_id, la.link + "/" + lb.link});
      }
    const bool kept = keep_all || std::any_of(keep.begin(), keep.end(), [&, a = a, b = b](const auto& k) {
      return (k.first == a && k.second == b) || (k.first == b && k.second == a);
    });
    if (closest < options.d_s && !kept) {
      built.dropped.push_back({la.link + "/" + lb.link, closest});
      continue;
    }
    built.setup.pairs.insert(built.setup.pairs.end(), these.begin(), these.end());
    ++built.link_pairs;
  }
  const std::size_t candidates = built.dropped.size() + static_cast<std::size_t>(built.link_pairs);
  if (candidates > 0 && static_cast<double>(built.dropped.size()) > kDroppedPairsWarning * static_cast<double>(candidates)) {
    char line[160];
    std::snprintf(line, sizeof line, "%zu of its %zu link pairs (more than %.0f %%) are closer than d_s = %g m at the start and dropped",
                  built.dropped.size(), candidates, 100 * kDroppedPairsWarning, options.d_s);
    mot::warn("SelfCollision '" + name + "': " + line + " (first: " + built.dropped.front().links +
              "); is the geometry right? Keep pairs with `keep`");
  }
  return built;
}

}  // namespace mot::constraints::velocity

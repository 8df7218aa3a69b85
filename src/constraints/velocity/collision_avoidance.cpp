#include "mot/constraints/velocity/collision_avoidance.h"

#include <stdexcept>

namespace mot::constraints::velocity {

CollisionAvoidance::CollisionAvoidance(model::ModelRef model, const collision::RobotGeometry& geometry,
                                       std::vector<collision::Shape> obstacles, const DamperOptions& options,
                                       const std::vector<std::string>& links, std::string name)
    : CollisionDamper(name, model, build(name, model, geometry, std::move(obstacles), options, links), options) {}

// The links' shapes first (each carried by its link), then the obstacles (carried by the world); one pair per
// (link shape, obstacle).
CollisionDamper::Setup CollisionAvoidance::build(const std::string& name, const model::ModelInterface& model,
                                                 const collision::RobotGeometry& geometry, std::vector<collision::Shape> obstacles,
                                                 const DamperOptions& options, const std::vector<std::string>& links) {
  checkDamperOptions(options, "CollisionAvoidance '" + name + "'");
  if (obstacles.empty()) throw std::invalid_argument("CollisionAvoidance '" + name + "': no obstacles (the world has no boxes or planes)");
  std::vector<const collision::LinkGeometry*> chosen;
  if (links.empty()) {
    for (const auto& l : geometry.links())
      if (!l.shapes.empty()) chosen.push_back(&l);
  } else {
    for (const auto& n : links) {
      const auto& l = geometry.link(n);  // throws with suggestions
      if (l.shapes.empty())
        throw std::invalid_argument("CollisionAvoidance '" + name + "': link '" + n + "' has no shapes (no URDF primitive, nothing to fit)");
      chosen.push_back(&l);
    }
  }
  std::vector<collision::Shape> shapes;
  std::vector<int> shape_link;
  std::vector<std::pair<int, std::string>> robot;  // shape index, link name
  for (const auto* l : chosen)
    for (const auto& s : l->shapes) {
      robot.emplace_back(static_cast<int>(shapes.size()), l->link);
      shapes.push_back(s);
      shape_link.push_back(l->link_id);
    }
  std::vector<CollisionDamper::Pair> pairs;
  for (std::size_t o = 0; o < obstacles.size(); ++o) {
    const int index = static_cast<int>(shapes.size());
    const std::string obstacle = obstacles[o].name.empty() ? "obstacle " + std::to_string(o) : obstacles[o].name;
    shapes.push_back(obstacles[o]);
    shape_link.push_back(-1);
    for (const auto& [s, link] : robot) pairs.push_back({s, index, model.linkId(link), -1, link + "/" + obstacle});
  }
  return Setup{collision::Collider(std::move(shapes)), std::move(shape_link), std::move(pairs)};
}

}  // namespace mot::constraints::velocity

#include "mot/io/replay.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "mot/collision/robot_geometry.h"
#include "mot/io/file_error.h"
#include "mot/io/run.h"

namespace mot::io {
namespace {

using json = nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Numbers rounded to 0.1 mm / 1e-4: the page stays small and nothing visible changes. JSON has no NaN: null.
json num(double x, double step = 1e-4) {
  if (!std::isfinite(x)) return nullptr;
  return std::round(x / step) * step;
}
json vec3(const Eigen::Vector3d& p) { return json::array({num(p.x()), num(p.y()), num(p.z())}); }
void appendPose(json& out, const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond r(T.linear());
  for (double x : {T.translation().x(), T.translation().y(), T.translation().z(), r.w(), r.x(), r.y(), r.z()})
    out.push_back(num(x));
}
json pose(const Eigen::Isometry3d& T) {
  json out = json::array();
  appendPose(out, T);
  return out;
}

json shapeJson(const collision::Shape& s) {
  json j;
  switch (s.type) {
    case collision::Shape::Type::Box: j = {{"type", "box"}, {"size", vec3(s.size)}}; break;
    case collision::Shape::Type::Cylinder: j = {{"type", "cylinder"}, {"radius", num(s.size[0])}, {"length", num(s.size[1])}}; break;
    case collision::Shape::Type::Capsule: j = {{"type", "capsule"}, {"radius", num(s.size[0])}, {"length", num(s.size[1])}}; break;
    case collision::Shape::Type::Sphere: j = {{"type", "sphere"}, {"radius", num(s.size[0])}}; break;
    case collision::Shape::Type::Plane: return nullptr;
    case collision::Shape::Type::Mesh: {  // the mesh itself (the constraints collide with its hull)
      json v = json::array(), f = json::array();
      for (const auto& p : s.mesh->vertices)
        for (int k = 0; k < 3; ++k) v.push_back(num(p[k]));
      for (const auto& t : s.mesh->triangles)
        for (int k = 0; k < 3; ++k) f.push_back(t[k]);
      j = {{"type", "mesh"}, {"vertices", v}, {"triangles", f}};
      break;
    }
  }
  j["pose"] = pose(s.pose);
  return j;
}

// Everything drawn of the robot, and per frame the link poses.
struct Robot {
  std::vector<std::string> names;  // drawn links
  std::vector<std::string> joints;  // the joint from each drawn link's parent ("" at the root, or not a URDF)
  std::vector<int> ids;            // their model link ids
  std::vector<int> bodies;         // their rigid bodies (links joined by fixed joints share one)
  json links = json::array();
  // per drawn link: box shapes (for the support polygon), in the link frame
  std::vector<std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>>> boxes;
};

// The same shapes the collision constraints use (mot/collision/robot_geometry.h: URDF primitives, capsules
// fitted elsewhere), plus mot sim's sole boxes.
Robot describeRobot(const LoadedProblem& p) {
  Robot robot;
  const auto& model = p.model();
  std::unique_ptr<collision::RobotGeometry> geometry;
  try {
    geometry = std::make_unique<collision::RobotGeometry>(model, p.modelPath());
  } catch (const std::exception&) {
    // an MJCF model: no URDF tree, a ball per link
  }
  const auto& sim = p.sim().options;
  const bool foot_boxes = sim.foot_size.allFinite();
  if (geometry) {
    for (const auto& link : geometry->links()) {
      json shapes = json::array();
      std::vector<std::pair<Eigen::Isometry3d, Eigen::Vector3d>> boxes;
      for (const auto& s : link.shapes) {
        shapes.push_back(shapeJson(s));
        if (s.type == collision::Shape::Type::Box) boxes.emplace_back(s.pose, s.size);
      }
      if (foot_boxes && std::find(sim.contact_links.begin(), sim.contact_links.end(), link.link) != sim.contact_links.end()) {
        // mot sim's sole box (simulator.h: Options::foot_size): its top face at the link origin
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation().z() = -0.5 * sim.foot_thickness;
        const Eigen::Vector3d size(sim.foot_size.x(), sim.foot_size.y(), sim.foot_thickness);
        shapes.push_back({{"type", "box"}, {"size", vec3(size)}, {"pose", pose(T)}});
        boxes.emplace_back(T, size);
      }
      robot.names.push_back(link.link);
      robot.joints.push_back(link.joint);
      robot.ids.push_back(link.link_id);
      robot.bodies.push_back(link.body);
      robot.links.push_back({{"name", link.link}, {"shapes", shapes}, {"fitted", link.fitted && boxes.empty()}});
      robot.boxes.push_back(std::move(boxes));
    }
  } else {  // not a URDF: a ball per link
    for (std::size_t k = 0; k < model.linkNames().size(); ++k) {
      robot.names.push_back(model.linkNames()[k]);
      robot.joints.emplace_back();
      robot.ids.push_back(static_cast<int>(k));
      robot.bodies.push_back(static_cast<int>(k));
      json ball = {{"type", "sphere"}, {"radius", 0.025}, {"pose", pose(Eigen::Isometry3d::Identity())}};
      robot.links.push_back({{"name", model.linkNames()[k]}, {"shapes", json::array({ball})}, {"fitted", true}});
      robot.boxes.emplace_back();
    }
  }
  return robot;
}

int drawnIndex(const Robot& robot, const std::string& name) {
  for (std::size_t i = 0; i < robot.names.size(); ++i)
    if (robot.names[i] == name) return static_cast<int>(i);
  return -1;
}

// The drawn links rigidly attached to `name` (its body's), as drawn-link indices.
std::vector<int> rigidGroup(const Robot& robot, const std::string& name) {
  const int self = drawnIndex(robot, name);
  if (self < 0) return {};
  std::vector<int> out;
  for (std::size_t i = 0; i < robot.bodies.size(); ++i)
    if (robot.bodies[i] == robot.bodies[static_cast<std::size_t>(self)]) out.push_back(static_cast<int>(i));
  return out;
}

// Andrew's monotone chain: the convex hull of 2-D points, counter-clockwise.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// One frame of the robot: q set on the private model, every drawn link's pose appended.
struct Frame {
  json poses = json::array();
  std::vector<Eigen::Isometry3d> T;  // per drawn link
};

Frame poseFrame(model::ModelInterface& model, const Robot& robot, const Eigen::VectorXd& q) {
  model.setJointPosition(q);
  model.update();
  Frame f;
  f.T.resize(robot.ids.size());
  for (std::size_t i = 0; i < robot.ids.size(); ++i) {
    model.getPose(robot.ids[i], f.T[i]);
    appendPose(f.poses, f.T[i]);
  }
  return f;
}

// The lowest point of the drawn boxes, cylinders and spheres (bounding boxes), for the ground's height.
double lowestPoint(const Robot& robot, const Frame& f) {
  double z = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    if (robot.links[i]["fitted"].get<bool>()) continue;
    for (const auto& [T, size] : robot.boxes[i])
      for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5);
        z = std::min(z, (f.T[i] * T * corner.cwiseProduct(size)).z());
      }
  }
  return z;
}

json jointsJson(const model::ModelInterface& model, const Robot& robot, std::vector<int>& q_index) {
  json joints = json::array();
  for (const auto& name : model.jointNames()) {
    const int iq = model.jointIndexQ(name);
    const int iv = model.jointIndexV(name);
    if (model.isFloatingBase() && iv < 6) continue;
    int link = -1;
    for (std::size_t i = 0; i < robot.joints.size(); ++i)
      if (robot.joints[i] == name) link = static_cast<int>(i);
    joints.push_back({{"name", name}, {"link", link}, {"min", num(model.qMin()[iq])}, {"max", num(model.qMax()[iq])}});
    q_index.push_back(iq);
  }
  return joints;
}

void addWorld(json& data, const sim::World& world, bool floating_base, double ground_z) {
  json objects = json::array();
  if (sim::hasGround(world, floating_base) && std::isfinite(ground_z)) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation().z() = ground_z;
    objects.push_back({{"type", "plane"}, {"name", "ground"}, {"pose", pose(T)}});
  }
  for (const auto& b : world.boxes) objects.push_back({{"type", "box"}, {"name", b.name}, {"size", vec3(b.size)}, {"pose", pose(b.pose)}});
  for (const auto& pl : world.planes) objects.push_back({{"type", "plane"}, {"name", pl.name}, {"pose", pose(pl.pose)}});
  data["world"] = objects;
}

std::string stemOf(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// The rows drawn: the first, then one every 1/fps seconds, and the last.
std::vector<int> frameRows(const Log& log, int t_col, double fps) {
  std::vector<int> rows{0};
  for (int r = 1; r < log.rows(); ++r)
    if (log.at(r, t_col) - log.at(rows.back(), t_col) >= 1.0 / fps - 1e-9 || r == log.rows() - 1) rows.push_back(r);
  return rows;
}

// The support polygon's corners of one contact: the lowest face of its rigid group's boxes (corners within
// 5 mm of the group's lowest), or its origin when it draws none. Returns that lowest height.
double soleCorners(const Robot& robot, const Frame& f, const std::vector<int>& group, const Eigen::Isometry3d& T,
                   std::vector<Eigen::Vector2d>& corners) {
  std::vector<Eigen::Vector3d> pts;
  for (const int g : group)
    if (g >= 0)
      for (const auto& [B, size] : robot.boxes[static_cast<std::size_t>(g)])
        for (int n = 0; n < 8; ++n) {
          const Eigen::Vector3d corner(n & 1 ? 0.5 : -0.5, n & 2 ? 0.5 : -0.5, n & 4 ? 0.5 : -0.5);
          pts.push_back(f.T[static_cast<std::size_t>(g)] * B * corner.cwiseProduct(size));
        }
  if (pts.empty()) pts.push_back(T.translation());
  double zmin = std::numeric_limits<double>::infinity();
  for (const auto& pt : pts) zmin = std::min(zmin, pt.z());
  for (const auto& pt : pts)
    if (pt.z() < zmin + 5e-3) corners.emplace_back(pt.x(), pt.y());
  return zmin;
}

// What the replay draws over the robot, read from the log frame by frame: the tasks' points and their
// references (columns <task>_x… and <task>_ref_x…), mot sim's contact wrenches and support polygon, the
// force-torque sensors' wrenches.
class Overlays {
 public:
  Overlays(const LoadedProblem& p, const Log& log, const Robot& robot) : log_(log), robot_(robot) {
    for (const auto& name : p.taskNames()) {
      const int col = log.find(name + "_x"), ref_col = log.find(name + "_ref_x");
      if (col < 0) continue;
      // The node's point: none when the file's `indices` keep only a Cartesian task's orientation.
      const auto point = p.taskNode(name)->trackedPoint();
      if (point) tracked_.push_back({name, point->link < 0, point->frame, col, ref_col});
    }
    for (const auto& link : p.sim().options.contact_links) {
      const int d = drawnIndex(robot, link);
      if (d < 0) continue;
      contacts_.push_back({link, d, log.find(link + "_fx"), log.find(link + "_contact"), rigidGroup(robot, link)});
    }
    // Force-torque sensors (mot sim's ft_<link>_* columns): what the sensor's side pushes with, drawn like a
    // contact's force but in no support polygon.
    for (const auto& name : log.columns()) {
      if (name.rfind("ft_", 0) != 0 || name.size() < 7 || name.compare(name.size() - 3, 3, "_fx") != 0) continue;
      const std::string link = name.substr(3, name.size() - 6);
      const int d = drawnIndex(robot, link);
      if (d >= 0) sensors_.push_back({link, d, log.find(name), -1, {}});
    }
    target_pos_.assign(tracked_.size(), json::array());
    target_ref_.assign(tracked_.size(), json::array());
    wrench_point_.assign(contacts_.size(), json::array());
    wrench_force_.assign(contacts_.size(), json::array());
    sensor_point_.assign(sensors_.size(), json::array());
    sensor_force_.assign(sensors_.size(), json::array());
  }

  /// Row r's overlays; `model` is at row r's configuration (f its poses).
  void add(int r, const model::ModelInterface& model, const Frame& f) {
    for (std::size_t k = 0; k < tracked_.size(); ++k) {
      const auto& tr = tracked_[k];
      Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
      if (tr.base >= 0) model.getPose(tr.base, base);
      auto read = [&](int col) {
        return col < 0 ? Eigen::Vector3d::Constant(kNaN) : Eigen::Vector3d(base * vector3At(r, col));
      };
      (tr.com ? com_pos_ : target_pos_[k]).push_back(vec3(read(tr.col)));
      (tr.com ? com_ref_ : target_ref_[k]).push_back(vec3(read(tr.ref_col)));
    }
    for (std::size_t k = 0; k < sensors_.size(); ++k) {
      const Eigen::Isometry3d& T = f.T[static_cast<std::size_t>(sensors_[k].drawn)];
      sensor_point_[k].push_back(vec3(T.translation()));
      sensor_force_[k].push_back(vec3(T.linear() * vector3At(r, sensors_[k].fx)));
    }
    std::vector<Eigen::Vector2d> corners;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      const auto& c = contacts_[k];
      const Eigen::Isometry3d& T = f.T[static_cast<std::size_t>(c.drawn)];
      if (c.fx >= 0) {
        wrench_point_[k].push_back(vec3(T.translation()));
        wrench_force_[k].push_back(vec3(T.linear() * vector3At(r, c.fx)));
      }
      if (c.contact >= 0 && log_.at(r, c.contact) < 0.5) continue;  // lifted off: not in the support
      lowest = std::min(lowest, soleCorners(robot_, f, c.group, T, corners));
    }
    if (!contacts_.empty()) {
      json poly = json::array();
      for (const auto& c : convexHull(corners)) poly.push_back({num(c.x()), num(c.y())});
      support_.push_back(poly);
      support_z_.push_back(num(std::isfinite(lowest) ? lowest : 0.0));
    }
  }

  /// The overlays' keys: com, targets, wrenches, support, support_z.
  void write(json& data) const {
    for (std::size_t k = 0; k < tracked_.size(); ++k) {
      if (tracked_[k].com)
        data["com"] = {{"pos", com_pos_}, {"ref", com_ref_}};
      else
        data["targets"].push_back({{"name", tracked_[k].name}, {"pos", target_pos_[k]}, {"ref", target_ref_[k]}});
    }
    for (std::size_t k = 0; k < contacts_.size(); ++k)
      if (contacts_[k].fx >= 0)
        data["wrenches"].push_back({{"link", contacts_[k].link}, {"point", wrench_point_[k]}, {"force", wrench_force_[k]}});
    for (std::size_t k = 0; k < sensors_.size(); ++k)
      data["wrenches"].push_back({{"link", sensors_[k].link + " (force-torque sensor)"}, {"point", sensor_point_[k]},
                                  {"force", sensor_force_[k]}});
    if (!contacts_.empty()) {
      data["support"] = support_;
      data["support_z"] = support_z_;
    }
  }

 private:
  struct Tracked {
    std::string name;
    bool com;
    int base;  // Cartesian: base link id, -1 world
    int col, ref_col;
  };
  // A contact (mot sim's wrench columns, and the links whose boxes make the support polygon) or a sensor.
  struct ContactCols {
    std::string link;
    int drawn, fx, contact;
    std::vector<int> group;
  };
  Eigen::Vector3d vector3At(int r, int col) const {
    return Eigen::Vector3d(log_.at(r, col), log_.at(r, col + 1), log_.at(r, col + 2));
  }

  const Log& log_;
  const Robot& robot_;
  std::vector<Tracked> tracked_;
  std::vector<ContactCols> contacts_, sensors_;
  json com_pos_ = json::array(), com_ref_ = json::array(), support_ = json::array(), support_z_ = json::array();
  std::vector<json> target_pos_, target_ref_, wrench_point_, wrench_force_, sensor_point_, sensor_force_;
};

// The plots under the replay (at most ~1500 points each): the tasks' errors, and the chosen joints (or the
// five that came closest to a limit, relative to their range) against their limits.
json plotsJson(const LoadedProblem& p, const Log& log, const model::ModelInterface& model, const json& joints,
               const std::vector<int>& joint_q, const std::vector<int>& q_cols, const ReplayOptions& options) {
  const int t_col = log.column("t");
  const int stride = std::max(1, log.rows() / 1500);
  json pt = json::array();
  for (int r = 0; r < log.rows(); r += stride) pt.push_back(num(log.at(r, t_col), 1e-6));
  auto series = [&](int col, double step) {
    json v = json::array();
    for (int r = 0; r < log.rows(); r += stride) v.push_back(num(log.at(r, col), step));
    return v;
  };
  json errors = json::array();
  for (const auto& name : p.taskNames())
    if (const int col = log.find(name + "_error"); col >= 0) errors.push_back({{"name", name}, {"values", series(col, 1e-7)}});
  json plots = json::array();
  if (!errors.empty()) plots.push_back({{"title", "task errors"}, {"unit", ""}, {"t", pt}, {"series", errors}});
  std::vector<std::string> chosen = options.joints;
  if (chosen.empty()) {
    std::vector<std::pair<double, std::string>> closest;
    for (std::size_t j = 0; j < joint_q.size(); ++j) {
      const int iq = joint_q[j];
      const double lo = model.qMin()[iq], hi = model.qMax()[iq];
      if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) continue;
      double m = std::numeric_limits<double>::infinity();
      for (int r = 0; r < log.rows(); ++r) {
        const double x = log.at(r, q_cols[static_cast<std::size_t>(iq)]);
        m = std::min(m, std::min(x - lo, hi - x) / (hi - lo));
      }
      closest.emplace_back(m, joints[j]["name"].get<std::string>());
    }
    std::sort(closest.begin(), closest.end());
    for (std::size_t k = 0; k < std::min<std::size_t>(5, closest.size()); ++k) chosen.push_back(closest[k].second);
  }
  json joint_series = json::array();
  for (const auto& name : chosen) {
    const int iq = model.jointIndexQ(name);  // throws, with suggestions, on an unknown joint
    joint_series.push_back({{"name", name},
                            {"values", series(q_cols[static_cast<std::size_t>(iq)], 1e-5)},
                            {"min", num(model.qMin()[iq])},
                            {"max", num(model.qMax()[iq])}});
  }
  if (!joint_series.empty()) plots.push_back({{"title", "joints (rad)"}, {"unit", "rad"}, {"t", pt}, {"series", joint_series}});
  return plots;
}


}  // namespace

std::string replayJson(const LoadedProblem& p, const Log& log, const ReplayOptions& options) {
  if (log.rows() == 0) throw std::invalid_argument("replay of " + p.path() + ": the log has no rows");
  if (!(options.fps >= 1.0)) throw std::invalid_argument("replay: fps must be >= 1");
  auto model = model::loadModel(p.modelPath(), p.loadOptions());
  const Robot robot = describeRobot(p);
  const int t_col = log.column("t");
  const auto q_names = coordinateNames(*model, false);
  std::vector<int> q_cols;
  for (const auto& n : q_names) q_cols.push_back(log.column(n));

  json data;
  data["title"] = options.title.empty() ? stemOf(p.path()) : options.title;
  data["links"] = robot.links;
  std::vector<int> joint_q;
  data["joints"] = jointsJson(*model, robot, joint_q);

  Overlays overlays(p, log, robot);
  json t = json::array(), poses = json::array(), q = json::array();
  Eigen::VectorXd qr(model->nq());
  double ground_z = kNaN;
  for (const int r : frameRows(log, t_col, options.fps)) {
    for (int i = 0; i < model->nq(); ++i) qr[i] = log.at(r, q_cols[static_cast<std::size_t>(i)]);
    if (!qr.allFinite()) continue;  // a diverged simulation's last row
    const Frame f = poseFrame(*model, robot, qr);
    if (!std::isfinite(ground_z)) ground_z = lowestPoint(robot, f);
    t.push_back(num(log.at(r, t_col), 1e-6));
    poses.push_back(f.poses);
    json qj = json::array();
    for (const int k : joint_q) qj.push_back(num(qr[k]));
    q.push_back(qj);
    overlays.add(r, *model, f);
  }
  data["t"] = t;
  data["poses"] = poses;
  data["q"] = q;
  overlays.write(data);
  const double sim_ground = options.ground_height;
  addWorld(data, p.sim().options.world, p.model().isFloatingBase(), std::isfinite(sim_ground) ? sim_ground : ground_z);
  data["plots"] = plotsJson(p, log, *model, data["joints"], joint_q, q_cols, options);
  return data.dump();
}

std::string replayJsonForce(const LoadedProblem& p, const Eigen::VectorXd& x, const ReplayOptions& options) {
  const auto contacts = p.contacts();
  if (!contacts) throw std::invalid_argument("replayJsonForce: " + p.path() + " is not a force problem");
  if (x.size() != contacts->n())
    throw std::invalid_argument("replayJsonForce: the solution has " + std::to_string(x.size()) + " values, the contacts " +
                                std::to_string(contacts->n()));
  auto model = model::loadModel(p.modelPath(), p.loadOptions());
  const Robot robot = describeRobot(p);
  const Frame f = poseFrame(*model, robot, p.initialConfiguration());
  json data;
  data["title"] = options.title.empty() ? stemOf(p.path()) : options.title;
  data["links"] = robot.links;
  std::vector<int> joint_q;
  data["joints"] = jointsJson(*model, robot, joint_q);
  data["t"] = json::array({0.0});
  data["poses"] = json::array({f.poses});
  json q = json::array();
  for (const int k : joint_q) q.push_back(num(p.initialConfiguration()[k]));
  data["q"] = json::array({q});
  Eigen::Vector3d com;
  model->getCOM(com);
  data["com"] = {{"pos", json::array({vec3(com)})}};
  // Each contact stands on a slab tilted as its frame (the two rocks), and pushes with its wrench's force.
  json world = json::array();
  for (int i = 0; i < contacts->size(); ++i) {
    const int d = drawnIndex(robot, contacts->linkName(i));
    Eigen::Isometry3d T;
    model->getPose(model->linkId(contacts->linkName(i)), T);
    Eigen::Isometry3d slab = T;
    slab.translation() += T.linear() * Eigen::Vector3d(0, 0, -0.03);
    world.push_back({{"type", "box"}, {"name", "rock " + contacts->linkName(i)}, {"size", {0.3, 0.2, 0.06}}, {"pose", pose(slab)}});
    const Eigen::Vector3d force = x.segment<3>(contacts->offset(i));
    data["wrenches"].push_back({{"link", contacts->linkName(i)},
                                {"point", json::array({vec3(d >= 0 ? Eigen::Vector3d(f.T[static_cast<std::size_t>(d)].translation()) : Eigen::Vector3d(T.translation()))})},
                                {"force", json::array({vec3(force)})}});
  }
  data["world"] = world;
  data["plots"] = json::array();
  return data.dump();
}

void writeReplayHtml(const std::string& path, const std::string& json_text, const std::string& viewer_dir) {
  auto read = [&](const std::string& name) {
    const std::string file = (std::filesystem::path(viewer_dir) / name).string();
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw std::runtime_error("the replay viewer's " + name + " is missing (" + file +
                               "): build MoT with the viewer (scripts/deps.sh installs node and npm; viewer/README.md)");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string page = read("template.html");
  std::string js = read("viewer.js");
  // Neither text may close its <script> element early. JSON: every "</" becomes "<\/" and "<!--" becomes
  // "<\u0021--" (the same strings). JS: only "</script" (it occurs only in strings, regexes and comments, where
  // "<\/script" means the same; a blanket "</" rewrite would break `a</re/.test(s)`).
  auto replaceAll = [](std::string s, const std::string& from, const std::string& to, bool nocase) {
    auto find = [&](std::size_t from_at) {
      if (!nocase) return s.find(from, from_at);
      for (std::size_t i = from_at; i + from.size() <= s.size(); ++i)
        if (std::equal(from.begin(), from.end(), s.begin() + static_cast<std::ptrdiff_t>(i),
                       [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b)); }))
          return i;
      return std::string::npos;
    };
    for (std::size_t at = find(0); at != std::string::npos; at = find(at + to.size())) s.replace(at, from.size(), to);
    return s;
  };
  const std::string data = replaceAll(replaceAll(json_text, "</", "<\\/", false), "<!--", "<\\u0021--", false);
  js = replaceAll(js, "</script", "<\\/script", true);
  const std::string data_mark = "/*MOT_REPLAY_DATA*/", js_mark = "/*MOT_VIEWER_JS*/";
  const std::size_t at_data = page.find(data_mark), at_js = page.find(js_mark);
  if (at_data == std::string::npos || at_js == std::string::npos)
    throw std::runtime_error("the replay viewer's template.html in " + viewer_dir + " has no " +
                             (at_data == std::string::npos ? data_mark : js_mark) + " placeholder");
  std::string out;
  if (at_data < at_js) {
    out = page.substr(0, at_data) + data + page.substr(at_data + data_mark.size(), at_js - at_data - data_mark.size()) +
          js + page.substr(at_js + js_mark.size());
  } else {
    out = page.substr(0, at_js) + js + page.substr(at_js + js_mark.size(), at_data - at_js - js_mark.size()) +
          data + page.substr(at_data + data_mark.size());
  }
  std::ofstream f(path, std::ios::binary);
  if (!f || !(f << out)) throw std::runtime_error("cannot write the replay " + path);
}

}  // namespace mot::io

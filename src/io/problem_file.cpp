#include "mot/io/problem_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "mot/common/names.h"
#include "mot/io/schema.h"
#include "mot/io/stack_expression.h"
#include "mot/solvers/make_solver.h"
#include "mot/tasks/aggregated.h"
#include "mot/tasks/sub_task.h"
#include "task_factory.h"
#include "yaml_reader.h"

namespace mot::io {

using detail::attempt;
using detail::Reader;

int RunSettings::cycles() const { return static_cast<int>(std::llround(duration / dt)) + 1; }

struct LoadedProblem::Impl {
  // The ramps of one task, and its reference when the file was loaded.
  struct Trajectory {
    tasks::Task* task = nullptr;  // a task with a point reference (Task::trackedPoint)
    Eigen::Vector3d p0 = Eigen::Vector3d::Zero();  // its reference at the start
    std::vector<Ramp> ramps;
  };
  std::vector<Trajectory> trajectories;
};

LoadedProblem::LoadedProblem() : impl_(std::make_unique<Impl>()) {}
LoadedProblem::LoadedProblem(LoadedProblem&&) noexcept = default;
LoadedProblem& LoadedProblem::operator=(LoadedProblem&&) noexcept = default;
LoadedProblem::~LoadedProblem() = default;

tasks::Task::Ptr LoadedProblem::task(std::string_view name) const {
  return tasks_[static_cast<std::size_t>(findNameOrThrow(name, task_names_, "task"))];
}

tasks::Task::Ptr LoadedProblem::taskNode(std::string_view name) const {
  return task_nodes_[static_cast<std::size_t>(findNameOrThrow(name, task_names_, "task"))];
}

constraints::Constraint::Ptr LoadedProblem::constraint(std::string_view name) const {
  return constraints_[static_cast<std::size_t>(findNameOrThrow(name, constraint_names_, "constraint"))];
}

constraints::Constraint::Ptr LoadedProblem::constraintNode(std::string_view name) const {
  return constraint_nodes_[static_cast<std::size_t>(findNameOrThrow(name, constraint_names_, "constraint"))];
}

const char* LoadedProblem::variablesName() const {
  switch (variables_) {
    case Variables::Forces:
      return "forces";
    case Variables::InverseDynamics:
      return "inverse_dynamics";
    default:
      return "velocity";
  }
}

void LoadedProblem::setTime(double t) {
  for (auto& traj : impl_->trajectories) {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(), velocity = Eigen::Vector3d::Zero(),
                    acceleration = Eigen::Vector3d::Zero();
    for (const Ramp& ramp : traj.ramps) {
      double rate = 0, rate2 = 0;
      const double s = ramp.evaluate(t, rate, rate2);
      const Eigen::Vector3d direction(ramp.offset[0], ramp.offset[1], ramp.offset[2]);
      offset += direction * s;
      velocity += direction * rate;
      acceleration += direction * rate2;
    }
    traj.task->setPointReference(traj.p0 + offset, velocity, acceleration);
  }
}

void LoadedProblem::update() {
  model_->update();
  auto_stack_->update();
}

stack::AutoStack::Cycle LoadedProblem::step(Eigen::VectorXd& x) {
  model_->update();
  return auto_stack_->step(*solver_, x);
}

solvers::Status LoadedProblem::solve(Eigen::VectorXd& x) {
  return solver_->solve(auto_stack_->problem(), x);
}

std::vector<std::string> LoadedProblem::variableNames() const {
  if (variables_ == Variables::InverseDynamics) return layout_.variableNames(model_.get());
  if (!contacts_) return model_->vNames();
  static const char* const kAxes[6] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  std::vector<std::string> variables;
  for (int i = 0; i < contacts_->size(); ++i)
    for (int k = 0; k < contacts_->wrenchSize(); ++k) variables.push_back(contacts_->linkName(i) + "." + kAxes[k]);
  return variables;
}

std::vector<stack::LevelDiagnosis> LoadedProblem::diagnose(solvers::Status status, const Eigen::VectorXd& x) const {
  return stack::diagnose(*auto_stack_, *solver_, status, x, level_labels_, variableNames());
}

void LoadedProblem::resetSolver() {
  solver_ = solvers::makeSolver(auto_stack_->problem(), solver_options_);
}

namespace {

// The `solver` section's keys for each alternative of solvers::SolverOptions (the options' schema; see
// problem_file.h). `check`: the keys are checked against this type's (the file's own type).
struct SolverKeys {
  const Reader& node;
  bool check;
  void operator()(solvers::IhqpOptions& o) const {
    if (check && node.defined())
      node.checkKeys({"type", "regularization", "rank_tolerance", "max_iterations", "warm_start", "feasibility_tolerance"},
                     "the iHQP solver");
    o.regularization = node.number("regularization", o.regularization);
    o.rank_tolerance = node.number("rank_tolerance", o.rank_tolerance);
    o.qp.max_iterations = node.integer("max_iterations", o.qp.max_iterations, 1, 100000000);
    o.qp.warm_start = node.boolean("warm_start", o.qp.warm_start);
    o.qp.feasibility_tolerance = node.number("feasibility_tolerance", o.qp.feasibility_tolerance);
    if (!(o.regularization >= 0)) node["regularization"].fail("regularization must be >= 0");
  }
  void operator()(solvers::EhqpOptions& o) const {
    if (check && node.defined()) node.checkKeys({"type", "rank_tolerance", "damping"}, "the eHQP solver");
    o.rank_tolerance = node.number("rank_tolerance", o.rank_tolerance);
    o.damping = node.number("damping", o.damping);
  }
};

bool isIdentifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// Number of coordinates of a joint in q (or v): up to the next joint's first coordinate.
int jointSize(const model::ModelInterface& model, const std::string& joint, bool in_q) {
  const int first = in_q ? model.jointIndexQ(joint) : model.jointIndexV(joint);
  int next = in_q ? model.nq() : model.nv();
  for (const auto& other : model.jointNames()) {
    const int k = in_q ? model.jointIndexQ(other) : model.jointIndexV(other);
    if (k > first && k < next) next = k;
  }
  return next - first;
}

std::string resolvePath(const std::string& yaml_path, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(yaml_path).parent_path() / p).lexically_normal().string();
}

// Label of a stack level's task: the names of the file, with the operators that combined them.
std::string label(const tasks::Task& t, const std::map<const tasks::Task*, std::string>& names) {
  if (const auto it = names.find(&t); it != names.end()) return it->second;
  return t.expression([&names](const tasks::Task& child) { return label(child, names); });
}

void applyWeight(tasks::Task& task, const Reader& w) {
  const int r = task.rows();
  if (w.isScalar()) {
    const double value = w.number();
    attempt(w, [&] {
      task.setWeight(value);
      return 0;
    });
    return;
  }
  Eigen::MatrixXd M;
  if (w.isSequence() && w.size() > 0 && w[std::size_t{0}].isSequence())
    M = w.matrix(r, r);
  else
    M = w.vector(r).asDiagonal();
  attempt(w, [&] {
    task.setWeight(M);
    return 0;
  });
}

RunSettings readRun(const Reader& run) {
  RunSettings out;
  if (!run.defined()) return out;
  run.checkKeys({"dt", "duration", "trajectories", "external_wrenches"}, "the run section");
  out.present = true;
  out.dt = run.number("dt", out.dt);
  if (!(out.dt > 0)) run["dt"].fail("dt must be > 0");
  out.duration = run.number("duration", out.duration);
  if (!(out.duration >= 0)) run["duration"].fail("duration must be >= 0");
  // The cycle count must fit the loop's counter (and a run of 2e9 cycles is weeks of computing anyway).
  if (!(out.duration / out.dt < 2.0e9)) {
    char text[160];
    std::snprintf(text, sizeof text, "duration / dt = %.3g cycles: more than 2e9, the most a run can have",
                  out.duration / out.dt);
    run[run.has("duration") ? "duration" : "dt"].fail(text);
  }
  return out;
}

Eigen::Isometry3d poseOf(const Reader& r) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (r.has("position")) T.translation() = r["position"].vector(3);
  if (r.has("rpy") && r.has("orientation")) r["rpy"].fail("give either 'rpy' or 'orientation', not both");
  if (r.has("rpy")) {
    const Eigen::VectorXd a = r["rpy"].vector(3);  // fixed axes x, y, z (URDF's convention): R = Rz Ry Rx
    T.linear() = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  if (r.has("orientation")) {
    const Eigen::VectorXd wxyz = r["orientation"].vector(4);
    if (!(wxyz.norm() > 0)) r["orientation"].fail("the quaternion must be non-zero");
    T.linear() = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix();
  }
  return T;
}

double friction(const Reader& r) {
  const double f = r.number("friction", 1.0);
  if (!(f >= 0) || !std::isfinite(f)) r["friction"].fail("friction must be finite and >= 0");
  return f;
}

std::vector<std::string> keyNames(const std::vector<KeyDoc>& docs) {
  std::vector<std::string> names;
  for (const auto& k : docs) names.push_back(k.name);
  return names;
}

}  // namespace

const std::vector<KeyDoc>& sectionKeys(std::string_view section) {
  static const std::vector<KeyDoc> sim = {
      {"substeps", "(2) physics steps per control period"},
      {"model_state", "measured | reference (measured): the model's configuration each cycle, the simulator's state or the IK's integrated reference"},
      {"contacts", "[links]: whose wrench, slip and lift-off are reported"},
      {"foot_size", "[x, y] m: a box of these extents under each contact link (default: the URDF's geometry)"},
      {"foot_thickness", "m (0.02)"},
      {"kp", "N m/rad (3000), or {default: ..., GROUP or JOINT: ...}: servo stiffness"},
      {"kd", "N m s/rad (30), or per group and joint as kp"},
      {"armature", "kg m² (0.01): reflected motor inertia on every joint"},
      {"friction", "(1) sliding friction of the robot's geoms"},
      {"self_collision", "(false) the robot's geoms also touch each other"},
      {"max_velocity", "rad/s or m/s (100): a faster coordinate means the simulation diverged"},
      {"fall", "{height_ratio: 0.5, tilt: 0.6 rad, stop: true}: a fall ends the run"}};
  static const std::vector<KeyDoc> world = {
      {"ground", "false | true | {height: auto | m, friction: 1}. Default: a ground under a floating base, none under "
                 "a fixed base (welded to the world where the URDF puts it). `auto` (the default height) places it at "
                 "the lowest point of the robot's collision geometry (meshes included; a fixed base's: not above the base's "
                 "origin) at the initial configuration, so it never intersects the robot at t = 0"},
      {"boxes", "[{name, size: [x, y, z] m, position: [3], rpy: [3] | orientation: [w, x, y, z], friction}]"},
      {"planes", "[{name, position: [3], rpy | orientation, friction}]: the pose's xy-plane"}};
  if (section == "sim") return sim;
  if (section == "world") return world;
  throw std::invalid_argument("sectionKeys: no section '" + std::string(section) + "' (sim, world)");
}

namespace {

void readSim(const Reader& sim, const Reader& world, const model::ModelInterface& model, double dt, SimSettings& out) {
  out.options.dt = dt;
  if (sim.defined()) {
    sim.checkKeys(keyNames(sectionKeys("sim")), "the sim section");
    out.present = true;
    auto& o = out.options;
    o.substeps = sim.integer("substeps", o.substeps, 1, 1000);
    if (sim.has("model_state")) {
      const Reader m = sim["model_state"];
      const int i = attempt(m, [&] { return findNameOrThrow(m.string(), {"measured", "reference"}, "model state"); });
      out.model_state = i == 0 ? SimSettings::ModelState::Measured : SimSettings::ModelState::Reference;
    }
    if (sim.has("contacts")) {
      const Reader c = sim["contacts"];
      o.contact_links = c.strings();
      for (std::size_t i = 0; i < o.contact_links.size(); ++i) {
        c[i].link(model);
        out.contact_locations.push_back({c[i].line(), c[i].column(), c[i].key()});
      }
    }
    if (sim.has("foot_size")) {
      const Eigen::VectorXd f = sim["foot_size"].vector(2);
      if (!(f.minCoeff() > 0)) sim["foot_size"].fail("foot_size must be > 0");
      o.foot_size = f;
    }
    o.foot_thickness = sim.number("foot_thickness", o.foot_thickness);
    if (!(o.foot_thickness > 0)) sim["foot_thickness"].fail("foot_thickness must be > 0");
    if (sim.has("kp")) o.kp = jointValues(sim["kp"], model, sim::kDefaultKp);
    if (sim.has("kd")) o.kd = jointValues(sim["kd"], model, sim::kDefaultKd);
    if (o.kp.size() && !o.kd.size()) o.kd = Eigen::VectorXd::Constant(model.nv(), sim::kDefaultKd);
    if (o.kd.size() && !o.kp.size()) o.kp = Eigen::VectorXd::Constant(model.nv(), sim::kDefaultKp);
    o.armature = sim.number("armature", o.armature);
    if (!(o.armature >= 0)) sim["armature"].fail("armature must be >= 0");
    o.friction = friction(sim);
    o.self_collision = sim.boolean("self_collision", false);
    o.max_velocity = sim.number("max_velocity", o.max_velocity);
    if (!(o.max_velocity > 0)) sim["max_velocity"].fail("max_velocity must be > 0");
    if (sim.has("fall")) {
      const Reader f = sim["fall"];
      f.checkKeys({"height_ratio", "tilt", "stop"}, "the fall detection");
      out.fall_height_ratio = f.number("height_ratio", out.fall_height_ratio);
      out.fall_tilt = f.number("tilt", out.fall_tilt);
      out.stop_on_fall = f.boolean("stop", out.stop_on_fall);
      if (!(out.fall_height_ratio >= 0 && out.fall_height_ratio < 1)) f["height_ratio"].fail("height_ratio must be in [0, 1)");
      if (!(out.fall_tilt > 0)) f["tilt"].fail("tilt must be > 0 (rad)");
    }
  }
  if (world.defined()) {
    world.checkKeys(keyNames(sectionKeys("world")), "the world section");
    auto& w = out.options.world;
    if (world.has("ground")) {
      const Reader g = world["ground"];
      if (g.isScalar()) {
        w.ground = g.boolean();
      } else {
        g.checkKeys({"height", "friction"}, "the ground");
        w.ground = true;  // asked for: a fixed base gets one too
        if (g.has("height") && !(g["height"].isScalar() && g["height"].string() == "auto")) w.ground_height = g["height"].number();
        w.ground_friction = friction(g);
      }
    }
    for (const char* kind : {"boxes", "planes"}) {
      if (!world.has(kind)) continue;
      const Reader list = world[kind];
      if (!list.isSequence()) list.fail("expected a list");
      const bool box = std::string(kind) == "boxes";
      for (std::size_t i = 0; i < list.size(); ++i) {
        const Reader e = list[i];
        if (box)
          e.checkKeys({"name", "size", "position", "rpy", "orientation", "friction"}, "a box");
        else
          e.checkKeys({"name", "position", "rpy", "orientation", "friction"}, "a plane");
        const std::string name = e.string("name", std::string(box ? "box" : "plane") + std::to_string(i));
        if (box) {
          sim::Box b;
          b.name = name;
          b.size = e.required("size").vector(3);
          if (!(b.size.minCoeff() > 0)) e["size"].fail("a box's size must be > 0");
          b.pose = poseOf(e);
          b.friction = friction(e);
          w.boxes.push_back(b);
        } else {
          sim::Plane pl;
          pl.name = name;
          pl.pose = poseOf(e);
          pl.friction = friction(e);
          w.planes.push_back(pl);
        }
      }
    }
  }
}

}  // namespace

// Reads a problem file into a LoadedProblem, one section per member function, in the order the sections
// depend on one another: model → contacts → variables → sim/world → tasks → constraints → stack → solver →
// trajectories → external wrenches.
class ProblemLoader {
 public:
  ProblemLoader(const std::string& path, const LoadOverrides& overrides, LoadedProblem& into)
      : path_(path), overrides_(overrides), p_(into) {}

  void load() {
    const Reader root = readDocument();
    root.checkKeys({"model", "variables", "contacts", "tasks", "constraints", "stack", "solver", "run", "sim", "world"},
                   "a problem file");
    p_.path_ = path_;
    p_.run_ = readRun(root["run"]);
    readModel(root.required("model"));
    readContacts(root["contacts"]);
    readVariables(root["variables"]);
    // The simulator's sections first: the world's objects are also what CollisionAvoidance keeps away from.
    readSim(root["sim"], root["world"], p_.model(), p_.run_.dt, p_.sim_);
    detail::BuildContext context = buildContext(root["run"]);
    readTasks(root.required("tasks"), context);
    if (root.has("constraints")) readConstraints(root["constraints"], context);
    readStack(overrides_.stack ? root["stack"] : root.required("stack"));
    readSolver(root["solver"]);
    const Reader run_node = root["run"];
    if (run_node.has("trajectories")) readTrajectories(run_node["trajectories"]);
    if (run_node.has("external_wrenches")) readExternalWrenches(run_node["external_wrenches"]);
  }

 private:
  // The file's text (kept: a stack expression's error points into it) and its YAML, duplicate keys refused.
  Reader readDocument() {
    auto file = std::make_shared<const std::string>(path_);
    std::ifstream in(path_);
    if (!in) throw FileError(path_, 0, 0, "", "cannot read the problem file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    content_ = buffer.str();
    YAML::Node document;
    try {
      document = YAML::Load(content_);
    } catch (const YAML::Exception& e) {
      throw FileError(path_, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg);
    }
    detail::refuseDuplicateKeys(path_, document);
    return Reader(file, document);
  }

  // ---- model and initial configuration ----
  void readModel(const Reader& model_node) {
    const std::string& path = path_;
    const LoadOverrides& overrides = overrides_;
    LoadedProblem& p = p_;
    model_node.checkKeys({"urdf", "mjcf", "srdf", "floating_base", "base", "initial_configuration"}, "the model section");
    // The robot: a URDF (urdf:) or an MJCF file (mjcf:, MuJoCo 3), one of them.
    if (model_node.has("urdf") == model_node.has("mjcf"))
      model_node.fail("the model section names its robot file: urdf: FILE or mjcf: FILE (one of them)");
    const Reader urdf = model_node.has("mjcf") ? model_node["mjcf"] : model_node["urdf"];
    if (model_node.has("mjcf")) {
      const std::string ext = std::filesystem::path(urdf.string()).extension().string();
      if (ext != ".xml" && ext != ".mjcf") urdf.fail("an MJCF file ends in .xml");
    }
    const std::string urdf_path = resolvePath(path, urdf.string());
    // The error_code overloads: the throwing ones throw filesystem_error on a name too long for the system
    // (fuzz_problem_file found it), which is one more way for the file not to be found.
    std::error_code no_file;
    if (!std::filesystem::is_regular_file(urdf_path, no_file)) urdf.fail("model file not found: " + urdf_path);
    model::LoadOptions options;
    options.floating_base = model_node.boolean("floating_base", false);
    if (model_node.has("base")) {
      if (!model_node.has("mjcf")) model_node["base"].fail("base names an MJCF scene's robot body (mjcf: FILE)");
      options.base = model_node["base"].string();
    }
    if (model_node.has("srdf")) {
      const Reader srdf = model_node["srdf"];
      options.srdf_path = resolvePath(path, srdf.string());
      if (!std::filesystem::is_regular_file(options.srdf_path, no_file))
        srdf.fail("SRDF file not found: " + options.srdf_path);
    }
    p.model_ = attempt(urdf, [&]() -> std::shared_ptr<model::ModelInterface> {
      if (overrides.load_model) return overrides.load_model(urdf_path, options);  // a unique_ptr, now shared
      return model::loadModel(urdf_path, options);
    });
    if (!p.model_) urdf.fail("the model loader returned no model");
    p.model_path_ = urdf_path;
    p.load_options_ = options;
    auto& model = *p.model_;
    p.q0_.resize(model.nq());
    model.neutral(p.q0_);
    if (model_node.has("initial_configuration")) {
      const Reader ic = model_node["initial_configuration"];
      ic.requireMap("the initial configuration (joint name: value)");
      // A structured binding enters a lambda through an init-capture ([&, &joint = joint]): clang before 16 cannot
      // capture one directly, and the fuzz preset builds with clang 14.
      for (const auto& [joint, value] : ic.entries()) {
        const int iq = attempt(value, [&, &joint = joint] { return model.jointIndexQ(joint); });
        const int size = jointSize(model, joint, true);
        if (size == 1)
          p.q0_[iq] = value.number();
        else
          p.q0_.segment(iq, size) = value.vector(size);
      }
    }
    attempt(model_node, [&] {
      model.setJointPosition(p.q0_);
      return 0;
    });
    model.update();  // tasks take their initial references from this state
  }

  // ---- contacts: a force problem ----
  void readContacts(const Reader& c) {
    if (!c.defined()) return;
    auto& model = *p_.model_;
    c.checkKeys({"links", "type"}, "the contacts section");
    const Reader links_node = c.required("links");
    const std::vector<std::string> links = links_node.strings();
    for (std::size_t i = 0; i < links.size(); ++i) links_node[i].link(model);
    auto type = force::ContactType::Surface;
    if (c.has("type")) {
      const Reader t = c["type"];
      const int i = attempt(t, [&] { return findNameOrThrow(t.string(), {"surface", "point"}, "contact type"); });
      type = i == 0 ? force::ContactType::Surface : force::ContactType::Point;
    }
    p_.contacts_ = attempt(c, [&] { return std::make_shared<force::Contacts>(p_.model_, links, type); });
  }

  // ---- the variables: x's layout (mot/stack/layout.h), named or inferred from the contacts ----
  void readVariables(const Reader& v) {
    LoadedProblem& p = p_;
    auto& model = *p.model_;
    p.variables_ = p.contacts_ ? Variables::Forces : Variables::Velocity;
    if (v.defined()) {
      const int i = attempt(v, [&] {
        return findNameOrThrow(v.string(), {"velocity", "forces", "inverse_dynamics"}, "variables (x's layout)");
      });
      p.variables_ = static_cast<Variables>(i);
      if (p.variables_ != Variables::Velocity && !p.contacts_)
        v.fail("variables: " + v.string() + " needs a contacts section (the wrench blocks' links)");
      if (p.variables_ == Variables::Velocity && p.contacts_)
        v.fail("variables: velocity takes no contacts section (x = v; contacts make x the wrenches)");
    }
    if (p.variables_ == Variables::InverseDynamics)
      p.layout_ = stack::Layout::inverseDynamics(model, *p.contacts_);
    else if (p.variables_ == Variables::Forces)
      p.layout_ = stack::Layout::forces(*p.contacts_);
    else
      p.layout_ = stack::Layout::velocity(model);
  }

  detail::BuildContext buildContext(const Reader& run_node) {
    LoadedProblem& p = p_;
    detail::BuildContext context{p.model_, p.contacts_, p.q0_, p.run_.dt, p.run_.present && run_node.has("dt"),
                                 {}, p.model_path_, p.sim_.options.world};
    context.acceleration = p.variables_ == Variables::InverseDynamics;  // each task at its blocks' columns
    context.earlier_constraint = [&p](const Reader& at) -> constraints::Constraint::Ptr {
      const std::string name = at.string();
      const auto it = std::find(p.constraint_names_.begin(), p.constraint_names_.end(), name);
      if (it == p.constraint_names_.end()) {
        if (p.constraint_names_.empty()) at.fail("unknown constraint '" + name + "': name a constraint defined above this one");
        attempt(at, [&] { return findNameOrThrow(name, p.constraint_names_, "constraint (defined above this one)"); });
        at.fail("unknown constraint '" + name + "'");
      }
      return p.constraints_[static_cast<std::size_t>(it - p.constraint_names_.begin())];
    };
    return context;
  }

  // Task and constraint names share one namespace, and each must be usable in a stack expression.
  void checkName(const std::string& name, const Reader& at) const {
    if (!isIdentifier(name))
      at.fail("'" + name + "' cannot be used in a stack expression: names are letters, digits and '_', not "
                           "starting with a digit");
    if (symbols_.tasks.count(name) || symbols_.constraints.count(name))
      at.fail("the name '" + name + "' is defined twice (task and constraint names share one namespace)");
  }

  // ---- tasks ----
  void readTasks(const Reader& tasks_node, const detail::BuildContext& context) {
    tasks_node.requireMap("the tasks (name: {type: ..., ...})");
    for (const auto& [name, spec] : tasks_node.entries()) {
      checkName(name, spec);
      tasks::Task::Ptr leaf = detail::buildTask(name, spec, context);
      readTaskOptions(*leaf, spec, context);
      tasks::Task::Ptr node = leaf;
      if (spec.has("indices")) {
        const Reader idx = spec["indices"];
        const std::vector<int> rows = idx.integers();
        node = attempt(idx, [&, &name = name] { return std::make_shared<tasks::SubTask>(leaf, rows, name); });
      }
      if (spec.has("weight")) applyWeight(*node, spec["weight"]);
      node->setActive(spec.boolean("active", true));
      if (context.acceleration) node = attempt(spec, [&] { return p_.layout_.place(node); });
      symbols_.tasks.emplace(name, node);
      labels_.emplace(node.get(), name);
      p_.task_names_.push_back(name);
      p_.tasks_.push_back(leaf);
      p_.task_nodes_.push_back(node);
    }
  }

  // The keys every task takes that its type's table does not: lambda, disabled_joints.
  void readTaskOptions(tasks::Task& leaf, const Reader& spec, const detail::BuildContext& context) {
    LoadedProblem& p = p_;
    auto& model = *p.model_;
    if (spec.has("lambda")) {
      const Reader l = spec["lambda"];
      // λ scales a velocity task's error (b = ẋ_ref + λe); no other family reads it: refused, not ignored.
      if (context.acceleration)
        l.fail("lambda is a velocity task's gain: an acceleration task's are kp (1/s²) and kd (1/s)");
      if (p.contacts_ != nullptr) l.fail("lambda is a velocity task's gain: a force task has no error gain");
      const double lambda = l.number();
      attempt(l, [&] {
        leaf.setLambda(lambda);
        return 0;
      });
    }
    if (spec.has("disabled_joints")) {
      const Reader dj = spec["disabled_joints"];
      // The mask is over the task's own columns: they are joints for a velocity task (x = v) and for a task
      // on q̈ alone (the acceleration family), not for the force family's or the dynamics' columns.
      const Blocks& blocks = leaf.blocks();
      const bool on_joints = p.contacts_ == nullptr ||
                             (blocks.size() == 1 && blocks[0].name == kAccelerationBlock && leaf.n() == model.nv());
      if (!on_joints)
        dj.fail("disabled_joints applies to tasks on the joints (a velocity task's v, an acceleration task's "
                "qddot); this task acts on " + describeBlocks(blocks));
      std::vector<bool> mask(static_cast<std::size_t>(leaf.n()), true);
      const std::vector<std::string> joints = dj.strings();
      for (std::size_t i = 0; i < joints.size(); ++i) {
        const int iv = attempt(dj[i], [&] { return model.jointIndexV(joints[i]); });
        const int size = jointSize(model, joints[i], false);
        for (int k = 0; k < size; ++k) mask[static_cast<std::size_t>(iv + k)] = false;
      }
      leaf.setActiveJointsMask(mask);
    }
  }

  // ---- constraints ----
  void readConstraints(const Reader& constraints_node, const detail::BuildContext& context) {
    constraints_node.requireMap("the constraints (name: {type: ..., ...})");
    for (const auto& [name, spec] : constraints_node.entries()) {
      checkName(name, spec);
      constraints::Constraint::Ptr leaf = detail::buildConstraint(name, spec, context);
      constraints::Constraint::Ptr node = leaf;
      if (spec.has("indices")) {
        const Reader idx = spec["indices"];
        const std::vector<int> rows = idx.integers();
        node = attempt(idx, [&, &name = name] { return std::make_shared<constraints::SubConstraint>(leaf, rows, name); });
      }
      node->setActive(spec.boolean("active", true));
      if (context.acceleration) node = attempt(spec, [&] { return p_.layout_.place(node); });
      symbols_.constraints.emplace(name, node);
      p_.constraint_names_.push_back(name);
      p_.constraints_.push_back(leaf);
      p_.constraint_nodes_.push_back(node);
    }
  }

  // ---- the stack ----
  void readStack(const Reader& stack_node) {
    const std::string& path = path_;
    const LoadOverrides& overrides = overrides_;
    const std::string& content = content_;
    LoadedProblem& p = p_;
    p.stack_expression_ = overrides.stack ? *overrides.stack : stack_node.string();
    stack::Stack stack;
    try {
      stack = buildStack(p.stack_expression_, symbols_);
    } catch (const ExpressionError& e) {
      // Point at the very character when the expression sits on one line of the file as written.
      int column = stack_node.column();
      const auto pos = static_cast<std::size_t>(std::max(stack_node.mark().pos, 0));
      const bool quoted = pos < content.size() && (content[pos] == '"' || content[pos] == '\'');
      if (!overrides.stack && content.compare(pos + (quoted ? 1 : 0), p.stack_expression_.size(), p.stack_expression_) == 0)
        column += (quoted ? 1 : 0) + e.column() - 1;
      const std::string where = overrides.stack ? "stack (from --stack)" : stack_node.key();
      // The expression with a caret under the column; a long one only around it (60 characters each side).
      const std::size_t at = static_cast<std::size_t>(std::max(e.column() - 1, 0));
      const std::size_t from = at > 60 ? at - 60 : 0;
      const std::string shown = (from > 0 ? "..." : "") + p.stack_expression_.substr(from, 120) +
                                (from + 120 < p.stack_expression_.size() ? "..." : "");
      throw FileError(path, overrides.stack ? 0 : stack_node.line(), overrides.stack ? 0 : column, where,
                      "in the stack expression at column " + std::to_string(e.column()) + ": " + e.reason() + "\n    " +
                          shown + "\n    " + std::string(at - from + (from > 0 ? 3 : 0), ' ') + "^");
    }
    // The constructor updates the stack once: problem() holds the file's first cycle.
    p.auto_stack_ = attempt(stack_node, [&] { return std::make_unique<stack::AutoStack>(std::move(stack)); });
    for (const auto& level : p.auto_stack_->stack().levels()) p.level_labels_.push_back(label(*level.task, labels_));
  }

  // ---- the solver ----
  void readSolver(const Reader& solver_node) {
    const LoadOverrides& overrides = overrides_;
    LoadedProblem& p = p_;
    std::string file_type = solvers::solverNames().front();
    if (solver_node.defined()) {
      solver_node.requireMap("the solver section");
      if (solver_node.has("type")) {
        const Reader t = solver_node["type"];
        file_type = attempt(t, [&] { return solvers::solverName(solvers::defaultSolverOptions(t.string())); });
      }
    }
    // The file's keys are checked against the file's type; an overridden type reads the keys it shares with it.
    solvers::SolverOptions file_options = solvers::defaultSolverOptions(file_type);
    std::visit(SolverKeys{solver_node, true}, file_options);
    if (overrides.solver && *overrides.solver != file_type) {
      p.solver_options_ = solvers::defaultSolverOptions(*overrides.solver);
      std::visit(SolverKeys{solver_node, false}, p.solver_options_);
    } else {
      p.solver_options_ = file_options;
    }
    attempt(solver_node, [&] {
      p.resetSolver();
      return 0;
    });
  }

  // ---- reference trajectories ----
  void readTrajectories(const Reader& list) {
    LoadedProblem& p = p_;
    auto& impl = *p.impl_;
    if (!list.isSequence()) list.fail("expected a list of trajectories");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Reader r = list[i];
      r.checkKeys({"task", "offset", "start", "duration", "profile"}, "a trajectory");
      const Reader task_key = r.required("task");
      const std::string task_name = task_key.string();
      const int k = attempt(task_key, [&] { return findNameOrThrow(task_name, p.task_names_, "task"); });
      tasks::Task* leaf = p.tasks_[static_cast<std::size_t>(k)].get();
      const auto point = leaf->trackedPoint();
      if (!point)
        task_key.fail("a trajectory drives a task's point reference, a CoM or Cartesian task's (velocity or "
                      "acceleration); '" + task_name + "' has none");
      Ramp ramp;
      ramp.task = task_name;
      const Eigen::VectorXd offset = r.required("offset").vector(3);
      for (int j = 0; j < 3; ++j) ramp.offset[j] = offset[j];
      ramp.start = r.number("start", 0.0);
      ramp.duration = r.number("duration", 1.0);
      if (!(ramp.duration > 0)) r["duration"].fail("duration must be > 0");
      if (r.has("profile")) {
        const Reader pr = r["profile"];
        const int j = attempt(pr, [&] { return findNameOrThrow(pr.string(), {"minimum_jerk", "linear"}, "profile"); });
        ramp.profile = j == 0 ? RampProfile::MinimumJerk : RampProfile::Linear;
      }
      auto it = std::find_if(impl.trajectories.begin(), impl.trajectories.end(),
                             [&](const auto& t) { return t.task == leaf; });
      if (it == impl.trajectories.end()) {
        LoadedProblem::Impl::Trajectory t;
        t.task = leaf;
        t.p0 = point->reference;
        impl.trajectories.push_back(t);
        it = impl.trajectories.end() - 1;
      }
      it->ramps.push_back(ramp);
      p.run_.trajectories.push_back(ramp);
    }
  }

  // ---- external wrenches (the admittance tasks' measurements in mot run; applied forces in mot sim) ----
  void readExternalWrenches(const Reader& list) {
    LoadedProblem& p = p_;
    auto& model = *p.model_;
    if (p.variables_ != Variables::Velocity) list.fail("external wrenches act on a velocity problem's robot");
    if (!list.isSequence()) list.fail("expected a list of wrenches ({link, force, torque, start, duration})");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Reader r = list[i];
      r.checkKeys({"link", "force", "torque", "start", "duration"}, "an external wrench");
      ExternalWrench w;
      w.link = r.required("link").link(model);
      if (!r.has("force") && !r.has("torque")) r.fail("an external wrench needs a force [3] or a torque [3] (or both)");
      if (r.has("force")) w.wrench.head<3>() = r["force"].vector(3);
      if (r.has("torque")) w.wrench.tail<3>() = r["torque"].vector(3);
      w.start = r.number("start", 0.0);
      w.duration = r.number("duration", w.duration);
      if (!(w.start >= 0) || !std::isfinite(w.start)) r["start"].fail("start must be finite and >= 0 (s)");
      if (!(w.duration > 0)) r["duration"].fail("duration must be > 0 (s; .inf for the whole run)");
      p.run_.external_wrenches.push_back(w);
    }
  }

  const std::string& path_;
  const LoadOverrides& overrides_;
  std::string content_;
  LoadedProblem& p_;
  StackSymbols symbols_;
  std::map<const tasks::Task*, std::string> labels_;
};

LoadedProblem loadProblem(const std::string& path, const LoadOverrides& overrides) {
  LoadedProblem p;  // built in place: the tasks are made against its model, and it is returned unmoved
  ProblemLoader(path, overrides, p).load();
  return p;
}

}  // namespace mot::io

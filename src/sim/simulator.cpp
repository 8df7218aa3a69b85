#include "mot/sim/simulator.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <sstream>

#include "mot/common/names.h"
#include "mot/model/mujoco/mujoco_model.h"

namespace mot::sim {

using model::mujoco::xmlEscape;

namespace {

constexpr int kRobotType = 2, kWorldType = 1;  // contype bits: robot geoms touch world geoms (see the header)

std::string poseXml(const Eigen::Isometry3d& T) {
  std::ostringstream o;
  o << std::setprecision(17);
  const Eigen::Quaterniond r(T.linear());
  o << "pos=\"" << T.translation().x() << ' ' << T.translation().y() << ' ' << T.translation().z() << "\" quat=\""
    << r.w() << ' ' << r.x() << ' ' << r.y() << ' ' << r.z() << "\"";
  return o.str();
}

void checkPositive(double x, const char* what) {
  if (!(x > 0) || !std::isfinite(x)) throw std::invalid_argument(std::string("sim: ") + what + " must be finite and > 0");
}

bool isMjcfPath(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".xml" || ext == ".mjcf";
}

// Lowest world z of a geom (box, sphere, capsule, cylinder, mesh; planes and others: +inf).
double lowestPoint(const mjModel* m, const mjData* d, int g) {
  const double* p = d->geom_xpos + 3 * g;
  const double* R = d->geom_xmat + 9 * g;  // row-major; column k = the geom's axis k in world
  const double* s = m->geom_size + 3 * g;
  const double zx = R[6], zy = R[7], zz = R[8];  // z components of the geom's axes
  switch (m->geom_type[g]) {
    case mjGEOM_BOX: return p[2] - std::abs(zx) * s[0] - std::abs(zy) * s[1] - std::abs(zz) * s[2];
    case mjGEOM_SPHERE: return p[2] - s[0];
    case mjGEOM_CAPSULE: return p[2] - std::abs(zz) * s[1] - s[0];
    case mjGEOM_CYLINDER: return p[2] - std::abs(zz) * s[1] - s[0] * std::sqrt(std::max(0.0, 1.0 - zz * zz));
    case mjGEOM_MESH: {  // its vertices, in the geom's frame
      const int mesh = m->geom_dataid[g];
      double low = std::numeric_limits<double>::infinity();
      for (int k = 0; k < m->mesh_vertnum[mesh]; ++k) {
        const float* v = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + k);
        low = std::min(low, p[2] + zx * v[0] + zy * v[1] + zz * v[2]);
      }
      return low;
    }
    default: return std::numeric_limits<double>::infinity();
  }
}

}  // namespace

// The scene of a URDF: MoT's physics MJCF of it (mot/model/mujoco: one body per link, its <collision>
// geometry, the joints' ranges and dynamics), the world, the actuators and the sensors, as MJCF text.
mjModel* Simulator::urdfScene(const std::string& urdf_path, const model::LoadOptions& load, const model::ModelInterface& control) {
  const bool feet = options_.foot_size.allFinite();
  model::mujoco::PhysicsMjcf physics;
  physics.robot_contype = kRobotType;
  physics.robot_conaffinity = kWorldType | (options_.self_collision ? kRobotType : 0);
  physics.friction[0] = options_.friction;
  physics.armature = options_.armature;
  std::ostringstream xml;
  xml << std::setprecision(17);
  if (feet) {
    for (const auto& link : options_.contact_links) {
      std::ostringstream g;
      g << std::setprecision(17) << "<geom name=\"" << xmlEscape(link) << "_sole\" type=\"box\" size=\""
        << options_.foot_size.x() / 2 << ' ' << options_.foot_size.y() / 2 << ' ' << options_.foot_thickness / 2
        << "\" pos=\"0 0 " << options_.foot_thickness / 2 << "\" contype=\"" << physics.robot_contype
        << "\" conaffinity=\"" << physics.robot_conaffinity << "\" friction=\"" << options_.friction
        << " 0.005 0.0001\"/>\n";
      physics.body_xml[link] += g.str();
    }
  }
  // Force-torque sensors: a site at each sensor link's origin, a force and a torque sensor on it.
  std::ostringstream sensors;
  for (const auto& link : ft_names_) {
    physics.body_xml[link] += "<site name=\"mot_ft_" + xmlEscape(link) + "\" size=\"0.005\"/>\n";
    sensors << "    <force name=\"mot_ft_" << xmlEscape(link) << "_f\" site=\"mot_ft_" << xmlEscape(link) << "\"/>\n"
            << "    <torque name=\"mot_ft_" << xmlEscape(link) << "_t\" site=\"mot_ft_" << xmlEscape(link) << "\"/>\n";
  }
  const World& w = options_.world;
  if (hasGround(w, control.isFloatingBase())) {
    // On a mocap body, so that reset() can place it (a geom of the world body itself is static: MuJoCo's
    // collision bounds keep its compiled place, and the feet would sink to z = 0).
    xml << "    <body name=\"mot_ground_body\" mocap=\"true\"><geom name=\"mot_ground\" type=\"plane\" size=\"0 0 1\" contype=\""
        << kWorldType << "\" conaffinity=\"" << kRobotType << "\" friction=\"" << w.ground_friction
        << " 0.005 0.0001\"/></body>\n";
  }
  for (std::size_t i = 0; i < w.boxes.size(); ++i) {
    const Box& b = w.boxes[i];
    const std::string name = b.name.empty() ? "box" + std::to_string(i) : b.name;
    xml << "    <geom name=\"world_" << xmlEscape(name) << "\" type=\"box\" size=\"" << b.size.x() / 2 << ' '
        << b.size.y() / 2 << ' ' << b.size.z() / 2 << "\" " << poseXml(b.pose) << " contype=\"" << kWorldType
        << "\" conaffinity=\"" << kRobotType << "\" friction=\"" << b.friction << " 0.005 0.0001\"/>\n";
  }
  for (std::size_t i = 0; i < w.planes.size(); ++i) {
    const Plane& p = w.planes[i];
    const std::string name = p.name.empty() ? "plane" + std::to_string(i) : p.name;
    xml << "    <geom name=\"world_" << xmlEscape(name) << "\" type=\"plane\" size=\"0 0 1\" " << poseXml(p.pose)
        << " contype=\"" << kWorldType << "\" conaffinity=\"" << kRobotType << "\" friction=\"" << p.friction
        << " 0.005 0.0001\"/>\n";
  }
  physics.worldbody_xml = xml.str();

  // The scene without actuators first: its joints must be the control model's (same URDF and options),
  // or the servos below would name joints the scene does not have.
  {
    const std::string bare = model::mujoco::urdfToPhysicsMjcf(urdf_path, load, physics);
    mjModel* check = model::mujoco::loadMjcfText(bare, "'" + urdf_path + "' (simulation scene)");
    std::vector<std::string> names;
    for (int j = 0; j < check->njnt; ++j) {
      const char* n = mj_id2name(check, mjOBJ_JOINT, j);
      names.emplace_back(n ? n : "joint" + std::to_string(j));
    }
    const int nq = check->nq, nv = check->nv;
    mj_deleteModel(check);
    if (nq != nq_ || nv != nv_ || names != control.jointNames())
      throw std::invalid_argument("sim: the scene of '" + urdf_path + "' has nq/nv " + std::to_string(nq) + "/" +
                                  std::to_string(nv) + " and " + std::to_string(names.size()) +
                                  " joints, the control model " + std::to_string(nq_) + "/" + std::to_string(nv_) + " and " +
                                  std::to_string(control.jointNames().size()) + " (not the same URDF and options?)");
  }

  std::ostringstream act;
  act << std::setprecision(17) << "  <actuator>\n";
  for (int i = first_joint_v_; i < nv_; ++i) {
    const double e = control.effortMax()[i];
    if (options_.actuation == Actuation::Torque)  // force = ctrl
      act << "    <general name=\"motor_" << xmlEscape(control.jointNameOfV(i)) << "\" joint=\""
          << xmlEscape(control.jointNameOfV(i)) << "\" gaintype=\"fixed\" biastype=\"none\" gainprm=\"1\"";
    else
      act << "    <general name=\"servo_" << xmlEscape(control.jointNameOfV(i)) << "\" joint=\""
          << xmlEscape(control.jointNameOfV(i)) << "\" gaintype=\"fixed\" biastype=\"affine\" gainprm=\"" << kp_[i]
          << "\" biasprm=\"0 " << -kp_[i] << ' ' << -kd_[i] << "\"";
    if (std::isfinite(e) && e > 0) act << " forcelimited=\"true\" forcerange=\"" << -e << ' ' << e << "\"";
    act << "/>\n";
  }
  act << "  </actuator>\n";
  if (!ft_names_.empty()) act << "  <sensor>\n" << sensors.str() << "  </sensor>\n";
  physics.tail_xml = act.str();

  mjcf_ = model::mujoco::urdfToPhysicsMjcf(urdf_path, load, physics, &skipped_meshes_);
  return model::mujoco::loadMjcfText(mjcf_, "'" + urdf_path + "' (simulation scene)");
}

// The scene of an MJCF robot: the file's robot as it is (its geoms, contact settings, joint ranges,
// damping, friction and armature: the model's maker's physics), without its actuators, sensors, keyframes
// and floor planes; MoT's world, actuators and sensors added to its spec.
mjModel* Simulator::mjcfScene(const std::string& path, const model::LoadOptions& load, const model::ModelInterface& control) {
  struct SpecDeleter {
    void operator()(mjSpec* s) const { mj_deleteSpec(s); }
  };
  std::unique_ptr<mjSpec, SpecDeleter> spec(model::mujoco::loadMjcfSpec(path, load.base));
  mjSpec* sp = spec.get();
  auto removeAll = [&](mjtObj type) {
    while (mjsElement* e = mjs_firstElement(sp, type))
      if (mjs_delete(sp, e) != 0) throw std::invalid_argument("sim: MJCF '" + path + "': cannot remove its " + mju_type2Str(type));
  };
  removeAll(mjOBJ_ACTUATOR);
  removeAll(mjOBJ_SENSOR);
  removeAll(mjOBJ_KEY);  // a keyframe's ctrl has the removed actuators' size
  mjsBody* world = mjs_findBody(sp, "world");
  // The file's floor (a plane of the world body) gives way to the world section's ground; its other world
  // geoms (a table, a wall) stay in the scene.
  std::vector<mjsElement*> floors;
  for (mjsElement* e = mjs_firstChild(world, mjOBJ_GEOM, 0); e; e = mjs_nextChild(world, e, 0))
    if (mjs_asGeom(e)->type == mjGEOM_PLANE) floors.push_back(e);
  for (mjsElement* e : floors) mjs_delete(sp, e);
  auto body = [&](const std::string& link, const char* what) -> mjsBody* {
    mjsBody* b = mjs_findBody(sp, link.c_str());
    if (!b)
      if (mjsElement* site = mjs_findElement(sp, mjOBJ_SITE, link.c_str())) b = mjs_getParent(site);
    if (!b) throw std::invalid_argument(std::string("sim: ") + what + " '" + link + "' is no body or site of '" + path + "'");
    return b;
  };
  // The world: MJCF's default contype/conaffinity 1 for what the robot's geoms meet.
  auto addWorldGeom = [&](const std::string& name, mjtGeom type, const Eigen::Isometry3d& pose, const Eigen::Vector3d& size,
                          double friction, mjsBody* parent) {
    mjsGeom* g = mjs_addGeom(parent, nullptr);
    mjs_setName(g->element, name.c_str());
    g->type = type;
    for (int k = 0; k < 3; ++k) {
      g->size[k] = size[k];
      g->pos[k] = pose.translation()[k];
    }
    const Eigen::Quaterniond r(pose.linear());
    g->quat[0] = r.w();
    g->quat[1] = r.x();
    g->quat[2] = r.y();
    g->quat[3] = r.z();
    g->contype = 1;
    g->conaffinity = 1;
    g->friction[0] = friction;
  };
  const World& w = options_.world;
  if (hasGround(w, control.isFloatingBase())) {  // on a mocap body, as in the URDF scene
    mjsBody* ground = mjs_addBody(world, nullptr);
    mjs_setName(ground->element, "mot_ground_body");
    ground->mocap = 1;
    addWorldGeom("mot_ground", mjGEOM_PLANE, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0, 0, 1), w.ground_friction, ground);
  }
  for (std::size_t i = 0; i < w.boxes.size(); ++i)
    addWorldGeom("world_" + (w.boxes[i].name.empty() ? "box" + std::to_string(i) : w.boxes[i].name), mjGEOM_BOX,
                 w.boxes[i].pose, w.boxes[i].size / 2, w.boxes[i].friction, world);
  for (std::size_t i = 0; i < w.planes.size(); ++i)
    addWorldGeom("world_" + (w.planes[i].name.empty() ? "plane" + std::to_string(i) : w.planes[i].name), mjGEOM_PLANE,
                 w.planes[i].pose, Eigen::Vector3d(0, 0, 1), w.planes[i].friction, world);
  if (options_.foot_size.allFinite())
    for (const auto& link : options_.contact_links) {
      mjsGeom* g = mjs_addGeom(body(link, "contact link"), nullptr);
      mjs_setName(g->element, (link + "_sole").c_str());
      g->type = mjGEOM_BOX;
      g->size[0] = options_.foot_size.x() / 2;
      g->size[1] = options_.foot_size.y() / 2;
      g->size[2] = options_.foot_thickness / 2;
      g->pos[2] = options_.foot_thickness / 2;
      g->contype = 1;
      g->conaffinity = 1;
      g->friction[0] = options_.friction;
    }
  for (const auto& link : ft_names_) {
    mjsSite* site = mjs_addSite(body(link, "force-torque sensor"), nullptr);
    mjs_setName(site->element, ("mot_ft_" + link).c_str());
    for (const auto& [suffix, type] : {std::pair<const char*, mjtSensor>{"_f", mjSENS_FORCE}, {"_t", mjSENS_TORQUE}}) {
      mjsSensor* s = mjs_addSensor(sp);
      mjs_setName(s->element, ("mot_ft_" + link + suffix).c_str());
      s->type = type;
      s->objtype = mjOBJ_SITE;
      mjs_setString(s->objname, ("mot_ft_" + link).c_str());
    }
  }
  addActuators(sp, control);
  mjModel* m = mj_compile(sp, nullptr);
  if (!m) throw std::invalid_argument("sim: MJCF '" + path + "' (simulation scene): " + mjs_getError(sp));
  std::vector<char> xml(1 << 20);
  char error[256] = "";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int need = mj_saveXMLString(sp, xml.data(), static_cast<int>(xml.size()), error, sizeof error);
    if (need <= 0) break;
    xml.resize(static_cast<std::size_t>(need) + 1);
  }
  mjcf_ = xml.data();
  return m;
}

// One actuator per 1-DoF joint: a servo, force = kp·ctrl − kp·q − kd·q̇ (ctrl carries the reference and the
// kd·v_ref feed-forward, see step()), or a motor, force = ctrl; saturated at ±effort.
void Simulator::addActuators(mjSpec_* spec, const model::ModelInterface& control) const {
  for (int i = first_joint_v_; i < nv_; ++i) {
    mjsActuator* a = mjs_addActuator(spec, nullptr);
    const std::string& joint = control.jointNameOfV(i);
    mjs_setName(a->element, ((options_.actuation == Actuation::Torque ? "motor_" : "servo_") + joint).c_str());
    a->trntype = mjTRN_JOINT;
    mjs_setString(a->target, joint.c_str());
    a->gaintype = mjGAIN_FIXED;
    for (double& g : a->gainprm) g = 0;
    for (double& b : a->biasprm) b = 0;
    if (options_.actuation == Actuation::Torque) {
      a->gainprm[0] = 1;
      a->biastype = mjBIAS_NONE;
    } else {
      a->gainprm[0] = kp_[i];
      a->biastype = mjBIAS_AFFINE;
      a->biasprm[1] = -kp_[i];
      a->biasprm[2] = -kd_[i];
    }
    a->ctrllimited = mjLIMITED_FALSE;
    const double e = control.effortMax()[i];
    if (std::isfinite(e) && e > 0) {
      a->forcelimited = mjLIMITED_TRUE;
      a->forcerange[0] = -e;
      a->forcerange[1] = e;
    } else {
      a->forcelimited = mjLIMITED_FALSE;
    }
  }
}

Simulator::Simulator(const std::string& urdf_path, const model::LoadOptions& load, const Options& options,
                     const model::ModelInterface& control)  // urdf_path: a URDF or an MJCF file
    : options_(options) {
  checkPositive(options.dt, "dt");
  if (options.substeps < 1) throw std::invalid_argument("sim: substeps must be >= 1");
  if (options.noslip_iterations < 0) throw std::invalid_argument("sim: noslip_iterations must be >= 0");
  checkPositive(options.max_velocity, "max_velocity");
  if (!(options.armature >= 0)) throw std::invalid_argument("sim: armature must be >= 0");
  if (!(options.friction >= 0)) throw std::invalid_argument("sim: friction must be >= 0");
  const bool feet = options.foot_size.allFinite();
  if (feet) {
    checkPositive(options.foot_size.x(), "foot_size");
    checkPositive(options.foot_size.y(), "foot_size");
    checkPositive(options.foot_thickness, "foot_thickness");
  }
  nq_ = control.nq();
  nv_ = control.nv();
  first_joint_v_ = control.isFloatingBase() ? 6 : 0;
  for (const auto& link : options.contact_links) control.linkId(link);  // unknown names: suggestions

  kp_ = options.kp.size() ? options.kp : Eigen::VectorXd::Constant(nv_, kDefaultKp);
  kd_ = options.kd.size() ? options.kd : Eigen::VectorXd::Constant(nv_, kDefaultKd);
  if (kp_.size() != nv_ || kd_.size() != nv_)
    throw std::invalid_argument("sim: kp and kd must have size nv = " + std::to_string(nv_));
  for (int i = first_joint_v_; i < nv_; ++i)
    if (!(kp_[i] >= 0) || !(kd_[i] >= 0) || !std::isfinite(kp_[i]) || !std::isfinite(kd_[i]))
      throw std::invalid_argument("sim: servo gains of '" + control.jointNameOfV(i) + "' must be finite and >= 0");
  const World& w = options.world;
  const bool ground = hasGround(w, control.isFloatingBase());
  if (ground && !(w.ground_friction >= 0)) throw std::invalid_argument("sim: world ground friction must be >= 0");
  for (const auto& b : w.boxes) {
    if (!(b.size.minCoeff() > 0) || !b.size.allFinite())
      throw std::invalid_argument("sim: world box '" + b.name + "' needs a positive, finite size");
    if (!(b.friction >= 0)) throw std::invalid_argument("sim: world box '" + b.name + "' friction must be >= 0");
  }
  for (const auto& link : options.ft_sensors) {
    control.linkId(link);  // unknown names: suggestions
    if (std::find(ft_names_.begin(), ft_names_.end(), link) != ft_names_.end())
      throw std::invalid_argument("sim: force-torque sensor '" + link + "' is listed twice");
    ft_names_.push_back(link);
  }
  if (isMjcfPath(urdf_path))
    m_ = mjcfScene(urdf_path, load, control);
  else
    m_ = urdfScene(urdf_path, load, control);
  m_->opt.timestep = options.dt / options.substeps;
  m_->opt.integrator = mjINT_IMPLICIT;
  m_->opt.noslip_iterations = options.noslip_iterations;
  if (options.cone == Cone::Elliptic) m_->opt.cone = mjCONE_ELLIPTIC;
  d_ = mj_makeData(m_);
  if (!d_) {
    mj_deleteModel(m_);
    throw std::runtime_error("sim: MuJoCo cannot allocate its data");
  }
  try {
    if (m_->nq != nq_ || m_->nv != nv_ || m_->nu != nv_ - first_joint_v_)
      throw std::invalid_argument("sim: the scene has nq/nv " + std::to_string(m_->nq) + "/" + std::to_string(m_->nv) +
                                  ", the control model " + std::to_string(nq_) + "/" + std::to_string(nv_));
    for (int j = 0; j < m_->njnt; ++j) {
      const char* n = mj_id2name(m_, mjOBJ_JOINT, j);
      joint_names_.emplace_back(n ? n : "joint" + std::to_string(j));
    }
    if (joint_names_ != control.jointNames())
      throw std::invalid_argument("sim: the scene's joints differ from the control model's (same URDF and options?)");
    dof_joint_.assign(static_cast<std::size_t>(nv_), 0);
    for (int i = 0; i < nv_; ++i) dof_joint_[static_cast<std::size_t>(i)] = m_->dof_jntid[i];
    for (int a = 0; a < m_->nu; ++a) {
      const int j = m_->actuator_trnid[2 * a];
      actuator_dof_.push_back(m_->jnt_dofadr[j]);
      actuator_qpos_.push_back(m_->jnt_qposadr[j]);
    }
    ground_geom_ = ground ? mj_name2id(m_, mjOBJ_GEOM, "mot_ground") : -1;
    for (const auto& link : ft_names_) {
      const int f = mj_name2id(m_, mjOBJ_SENSOR, ("mot_ft_" + link + "_f").c_str());
      const int t = mj_name2id(m_, mjOBJ_SENSOR, ("mot_ft_" + link + "_t").c_str());
      if (f < 0 || t < 0) throw std::invalid_argument("sim: force-torque sensor '" + link + "' is not in the scene (the world link?)");
      ft_force_adr_.push_back(m_->sensor_adr[f]);
      ft_torque_adr_.push_back(m_->sensor_adr[t]);
    }

    // Rigid groups: a body without a joint moves with its parent (a sole frame with its foot).
    body_group_.assign(static_cast<std::size_t>(m_->nbody), 0);
    for (int b = 1; b < m_->nbody; ++b)
      body_group_[static_cast<std::size_t>(b)] =
          m_->body_jntnum[b] > 0 ? b : body_group_[static_cast<std::size_t>(m_->body_parentid[b])];
    for (std::size_t k = 0; k < options.contact_links.size(); ++k) {
      const std::string& link = options.contact_links[k];
      int b = mj_name2id(m_, mjOBJ_BODY, link.c_str());
      const int site = b < 0 ? mj_name2id(m_, mjOBJ_SITE, link.c_str()) : -1;  // an MJCF's foot site
      if (site >= 0) b = m_->site_bodyid[site];
      if (b < 0) throw ContactLinkError("sim: contact link '" + link + "' is no body or site of the scene", k);
      const int group = body_group_[static_cast<std::size_t>(b)];
      bool has_geom = false;
      for (int g = 0; g < m_->ngeom; ++g)
        has_geom = has_geom || (m_->geom_bodyid[g] > 0 && body_group_[static_cast<std::size_t>(m_->geom_bodyid[g])] == group);
      if (!has_geom || group == 0)
        throw ContactLinkError("sim: contact link '" + link +
                                   "' has no collision geometry (neither its own nor a rigidly attached link's URDF "
                                   "<collision> shape or mesh file): give sim.foot_size", k);
      contact_links_.push_back(b);
      contact_sites_.push_back(site);
      contact_group_.push_back(group);
      contact_names_.push_back(link);
    }
  } catch (...) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }
  wrenches_.assign(contact_links_.size(), Vector6d::Zero());
  poses_.assign(contact_links_.size(), Eigen::Isometry3d::Identity());
  in_contact_.assign(contact_links_.size(), 0);
  ft_.assign(ft_names_.size(), Vector6d::Zero());
  external_.reserve(16);
  q_.setZero(nq_);
  v_.setZero(nv_);
  tau_.setZero(nv_);
  q_ref_.setZero(nq_);
  q_ref_end_.setZero(nq_);
  v_ref_.setZero(nv_);
  Eigen::VectorXd q0(nq_);
  control.neutral(q0);
  reset(q0);
  ground_placed_ = false;  // the first reset() the user makes places the ground
}

Simulator::~Simulator() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void Simulator::reset(const Eigen::Ref<const Eigen::VectorXd>& q0) {
  if (q0.size() != nq_ || !q0.allFinite())
    throw std::invalid_argument("Simulator::reset: q0 must be finite, of size nq = " + std::to_string(nq_));
  mj_resetData(m_, d_);
  Eigen::Map<Eigen::VectorXd>(d_->qpos, nq_) = q0;
  if (first_joint_v_ == 6) Eigen::Map<Eigen::Vector4d>(d_->qpos + 3).normalize();
  mj_kinematics(m_, d_);
  if (ground_geom_ >= 0) {
    const int ground_body = m_->geom_bodyid[ground_geom_];
    if (!ground_placed_) {
      double h = options_.world.ground_height;
      if (std::isnan(h)) {
        h = std::numeric_limits<double>::infinity();
        for (int g = 0; g < m_->ngeom; ++g)  // the robot's colliding geoms (not an MJCF's visual meshes)
          if (m_->geom_bodyid[g] > 0 && g != ground_geom_ && (m_->geom_contype[g] || m_->geom_conaffinity[g]))
            h = std::min(h, lowestPoint(m_, d_, g));
        // A fixed base stands where it is mounted: not above its base's origin (an arm whose links have no
        // geometry would otherwise stand in the ground up to its fingers).
        if (first_joint_v_ == 0)
          for (int b = 1; b < m_->nbody; ++b)
            if (m_->body_parentid[b] == 0 && b != ground_body) h = std::min(h, d_->xpos[3 * b + 2]);
        if (!std::isfinite(h)) h = 0.0;
      }
      ground_height_ = h;
      ground_placed_ = true;
    }
    // mj_resetData put the mocap body back at its compiled pose.
    d_->mocap_pos[3 * m_->body_mocapid[ground_body] + 2] = ground_height_;
  }
  mj_forward(m_, d_);
  for (int k = 0; k < 3; ++k) warnings_at_reset_[k] = 0;
  time_ = 0.0;
  q_ref_ = Eigen::Map<const Eigen::VectorXd>(d_->qpos, nq_);
  q_ref_end_ = q_ref_;
  v_ref_.setZero();
  sense();
}

void Simulator::setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref) {
  if (options_.actuation != Actuation::Servo)
    throw std::logic_error("sim: setReference drives position servos; these joints are torque motors (setTorque)");
  if (q_ref.size() != nq_ || v_ref.size() != nv_ || !q_ref.allFinite() || !v_ref.allFinite())
    throw std::invalid_argument("Simulator::setReference: q_ref (size nq = " + std::to_string(nq_) + ") and v_ref (size nv = " +
                                std::to_string(nv_) + ") must be finite");
  q_ref_ = q_ref;
  v_ref_ = v_ref;
}

void Simulator::diverged(const std::string& why, int dof, double t) const {
  const std::string joint = dof >= 0 ? joint_names_[static_cast<std::size_t>(dof_joint_[static_cast<std::size_t>(dof)])] : "";
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%.4f", t);
  throw SimulationError("simulation diverged at t = " + std::string(buffer) + " s" +
                            (joint.empty() ? "" : ", joint '" + joint + "'") + ": " + why,
                        t, joint);
}

void Simulator::checkFinite(double t) const {
  for (int i = 0; i < nv_; ++i) {
    const double x = d_->qvel[i];
    if (!std::isfinite(x)) diverged("non-finite velocity", i, t);
    if (std::abs(x) > options_.max_velocity) {
      char buffer[96];
      std::snprintf(buffer, sizeof buffer, "velocity %.3g beyond the bound %.3g (sim.max_velocity)", x, options_.max_velocity);
      diverged(buffer, i, t);
    }
  }
  for (int i = 0; i < nq_; ++i)
    if (!std::isfinite(d_->qpos[i])) diverged("non-finite position", -1, t);
}

void Simulator::setExternalWrench(std::string_view link, const Vector6d& wrench) {
  if (!wrench.allFinite()) throw std::invalid_argument("Simulator::setExternalWrench: the wrench on '" + std::string(link) + "' is not finite");
  const int b = mj_name2id(m_, mjOBJ_BODY, std::string(link).c_str());
  if (b <= 0) {
    std::vector<std::string> bodies;
    for (int i = 1; i < m_->nbody; ++i) bodies.emplace_back(mj_id2name(m_, mjOBJ_BODY, i) ? mj_id2name(m_, mjOBJ_BODY, i) : "");
    findNameOrThrow(link, bodies, "link for an external wrench");
  }
  for (auto& [body, w] : external_)
    if (body == b) {
      w = wrench;
      return;
    }
  external_.emplace_back(b, wrench);
}

void Simulator::clearExternalWrenches() { external_.clear(); }

void Simulator::setTorque(const Eigen::Ref<const Eigen::VectorXd>& tau) {
  if (options_.actuation != Actuation::Torque)
    throw std::logic_error("sim: setTorque needs Options::actuation = Torque (the joints are position servos)");
  if (tau.size() != nv_ || !tau.allFinite())
    throw std::invalid_argument("sim: setTorque needs a finite torque of size nv = " + std::to_string(nv_));
  for (std::size_t a = 0; a < actuator_dof_.size(); ++a) d_->ctrl[a] = tau[actuator_dof_[a]];
}

void Simulator::step() {
  const double h = m_->opt.timestep;
  // External wrenches: MuJoCo applies xfrc_applied at the body's centre of mass.
  mju_zero(d_->xfrc_applied, 6 * m_->nbody);
  for (const auto& [b, w] : external_) {
    double* x = d_->xfrc_applied + 6 * b;
    const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * b) - Eigen::Map<const Eigen::Vector3d>(d_->xipos + 3 * b);
    Eigen::Map<Eigen::Vector3d> force(x), torque(x + 3);
    force = w.head<3>();
    torque = w.tail<3>() + r.cross(w.head<3>());
  }
  const int bad[3] = {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS};
  for (int s = 0; s < options_.substeps; ++s) {
    const double tau = (s + 1) * h;
    if (options_.actuation == Actuation::Servo)
      for (std::size_t a = 0; a < actuator_dof_.size(); ++a) {
        const int dof = actuator_dof_[a], iq = actuator_qpos_[a];
        const double kp = kp_[dof];
        // kp·ctrl − kp·q − kd·q̇ = kp (q_ref(t) − q) + kd (v_ref − q̇)
        d_->ctrl[a] = q_ref_[iq] + v_ref_[dof] * tau + (kp > 0 ? kd_[dof] / kp * v_ref_[dof] : 0.0);
      }
    mj_step(m_, d_);
    for (int k = 0; k < 3; ++k)
      if (d_->warning[bad[k]].number > warnings_at_reset_[k]) {
        warnings_at_reset_[k] = d_->warning[bad[k]].number;
        diverged("MuJoCo reports a bad acceleration, velocity or position (it would reset the state)",
                 d_->warning[bad[k]].lastinfo < nv_ ? d_->warning[bad[k]].lastinfo : -1, time_ + tau);
      }
    checkFinite(time_ + tau);
  }
  time_ += options_.dt;
  for (std::size_t a = 0; a < actuator_dof_.size(); ++a)
    q_ref_end_[actuator_qpos_[a]] = q_ref_[actuator_qpos_[a]] + v_ref_[actuator_dof_[a]] * options_.dt;
  sense();
}

void Simulator::sense() {
  q_ = Eigen::Map<const Eigen::VectorXd>(d_->qpos, nq_);
  v_ = Eigen::Map<const Eigen::VectorXd>(d_->qvel, nv_);
  tau_.setZero();
  for (std::size_t a = 0; a < actuator_dof_.size(); ++a) tau_[actuator_dof_[a]] = d_->actuator_force[a];
  // MuJoCo's force and torque sensors give the wrench the parent exerts on the sensor's subtree (its
  // cfrc_int), in the site's frame at the site: the opposite of the convention in the header.
  for (std::size_t i = 0; i < ft_.size(); ++i) {
    ft_[i].head<3>() = -Eigen::Map<const Eigen::Vector3d>(d_->sensordata + ft_force_adr_[i]);
    ft_[i].tail<3>() = -Eigen::Map<const Eigen::Vector3d>(d_->sensordata + ft_torque_adr_[i]);
  }
  for (std::size_t i = 0; i < contact_links_.size(); ++i) {
    const int b = contact_links_[i], site = contact_sites_[i];
    poses_[i].setIdentity();
    poses_[i].translation() = Eigen::Map<const Eigen::Vector3d>(site >= 0 ? d_->site_xpos + 3 * site : d_->xpos + 3 * b);
    poses_[i].linear() =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(site >= 0 ? d_->site_xmat + 9 * site : d_->xmat + 9 * b);
    wrenches_[i].setZero();
    in_contact_[i] = 0;
  }
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    const int b1 = body_group_[static_cast<std::size_t>(m_->geom_bodyid[con.geom[0]])];
    const int b2 = body_group_[static_cast<std::size_t>(m_->geom_bodyid[con.geom[1]])];
    double f6[6];
    mj_contactForce(m_, d_, c, f6);
    // The contact frame's rows are its axes in world coordinates, the first the normal (from geom1 to
    // geom2); f6 is the force on geom2 (geom1 gets the opposite).
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(con.frame);
    const Eigen::Vector3d f = frame.transpose() * Eigen::Vector3d(f6[0], f6[1], f6[2]);
    const Eigen::Vector3d t = frame.transpose() * Eigen::Vector3d(f6[3], f6[4], f6[5]);
    const Eigen::Vector3d p(con.pos[0], con.pos[1], con.pos[2]);
    for (std::size_t i = 0; i < contact_links_.size(); ++i) {
      const int g = contact_group_[i];
      if (g != b1 && g != b2) continue;
      const double sign = g == b2 ? 1.0 : -1.0;
      const Eigen::Matrix3d& R = poses_[i].linear();
      const Eigen::Vector3d r = p - poses_[i].translation();
      wrenches_[i].head<3>() += sign * R.transpose() * f;
      wrenches_[i].tail<3>() += sign * R.transpose() * (r.cross(f) + t);
      if (f6[0] > 0) in_contact_[i] = 1;
    }
  }
}

}  // namespace mot::sim

#pragma once
// Simulator: the robot in MuJoCo 3's physics, position-servoed joints, for closing
// the loop of a MoT controller: sense → model update → stack update → solve → act (mot/io/sim_run.h runs it).
//
// The scene is MoT's own MJCF of the URDF (mot/model/mujoco: one body per link, the control model's
// inertials, so q and v have the control model's layout), plus:
//   - joints: the URDF's ranges enforced (MuJoCo's `limited`), its <dynamics> damping and friction
//     (frictionloss), and Options::armature on each;
//   - geometry: the URDF's <collision> boxes, cylinders, spheres, capsules and meshes (as their convex
//     hulls; a mesh whose file is absent is skipped and counted, skippedMeshes()); optionally a box under
//     each contact link (Options::foot_size), its bottom face at the link origin (a sole frame);
//   - the world: a ground plane, and boxes and planes at poses (World). A floating base stands on the
//     ground; a fixed base is welded to the world where the URDF puts it and has no ground unless
//     World::ground asks for one. The ground is placed at the lowest point of the robot's geometry at
//     reset() (a fixed base's: not above the base's origin) unless a height is given, so it never
//     intersects the robot at t = 0;
//   - sensors: a MuJoCo force and torque sensor at the origin of each Options::ft_sensors link (the model's
//     force-torque sensor frames, e.g. COMAN's l_arm_ft), read as forceTorque(i);
//   - actuators (Options::actuation), one per 1-DoF joint:
//       Servo (default): the torque τ = kp (q_ref(t) − q) + kd (v_ref − q̇),  saturated at ±effort (the
//         URDF's effort limit), with q_ref(t) moving linearly at v_ref over the control period
//         (setReference). MuJoCo's implicit integrator treats the kd term implicitly, so stiff servos on
//         light links stay stable.
//       Torque: a motor applying the commanded τ (setTorque, held over the control period), saturated at
//         ±effort: what an inverse-dynamics controller drives (mot/dynamics/inverse_dynamics.h).
// Contacts: the robot's geoms touch the world only, unless Options::self_collision.
//
// Units SI; frames: the world is the control model's world. Contact wrenches are the forces the world
// exerts on a contact link, summed over every geom rigidly attached to it (a sole frame's foot), as
// [f ; τ] at the link's origin, in the link's frame (mj_contactForce per contact).
//
// Errors: a model MuJoCo refuses, a contact link unknown or without geometry, sizes that differ from the
// control model: std::invalid_argument naming the culprit. A diverging simulation (NaN/Inf state, a
// velocity beyond Options::max_velocity, or MuJoCo's own bad-acceleration reset) throws SimulationError
// from step(), naming the time and the joint; the state then stays the last finite one.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mot/model/model_interface.h"

struct mjModel_;
struct mjData_;
struct mjSpec_;

namespace mot::sim {

/// A box obstacle: full extents (m), pose of its centre in the world.
struct Box {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d(1.0, 1.0, 0.1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double friction = 1.0;
};

/// A plane: the xy-plane of `pose` (its normal is pose's z axis), infinite.
struct Plane {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double friction = 1.0;
};

struct World {
  /// A ground plane; unset: one under a floating base, none under a fixed base (welded to the world).
  std::optional<bool> ground;
  /// Height of the ground plane (m); NaN: the lowest point of the robot's geometry at reset().
  double ground_height = std::numeric_limits<double>::quiet_NaN();
  double ground_friction = 1.0;
  std::vector<Box> boxes;
  std::vector<Plane> planes;
};

/// Whether the scene has a ground: World::ground, or by default a floating base's.
inline bool hasGround(const World& world, bool floating_base) { return world.ground.value_or(floating_base); }

enum class Actuation { Servo, Torque };
enum class Cone { Pyramidal, Elliptic };

struct Options {
  double dt = 1e-3;  ///< control period, s
  Actuation actuation = Actuation::Servo;
  int substeps = 2;  ///< physics steps per control period (MuJoCo timestep = dt / substeps)
  World world;
  /// Links whose contact wrench is reported (feet, sole frames). Each needs geometry on itself or on a link
  /// rigidly attached to it (or foot_size).
  std::vector<std::string> contact_links;
  /// When finite: a box of these x, y extents (m) and foot_thickness under each contact link.
  Eigen::Vector2d foot_size = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double foot_thickness = 0.02;
  /// Servo gains per velocity coordinate (size nv, the floating base's ignored), N m/rad and N m s/rad;
  /// empty: kDefaultKp and kDefaultKd on every joint.
  Eigen::VectorXd kp, kd;
  double armature = 0.01;      ///< kg m², reflected motor inertia on every joint
  double friction = 1.0;       ///< sliding friction of the robot's geoms (MuJoCo takes the larger of a pair)
  bool self_collision = false;  ///< robot geoms also touch each other (parent-child pairs never do)
  /// Links with a force-torque sensor at their origin (forceTorque(i)); typically the model's
  /// forceTorqueSensors() that a controller reads.
  std::vector<std::string> ft_sensors;
  double max_velocity = 100.0;  ///< rad/s or m/s: a faster coordinate means the simulation diverged
  /// MuJoCo's friction cone: Pyramidal (its default; per axis |f_x|, |f_y| ≤ μ f_n bounds its edges) or
  /// Elliptic (‖f_t‖ ≤ μ f_n, the physical cone).
  Cone cone = Cone::Pyramidal;
  /// MuJoCo's no-slip post-solver iterations (mjOption::noslip_iterations). 0 (MuJoCo's default): its soft
  /// contacts creep under any tangential load (measured: 1 cm/s down a 45° slope at 80 % of μ). With
  /// Elliptic cones a few iterations make static friction hold, as a rigid contact would, inside the cone
  /// (they do not stop the creep of pyramidal cones: measured in
  /// tests/sim/inverse_dynamics_sim_test.cpp).
  int noslip_iterations = 0;
};

inline constexpr double kDefaultKp = 3000.0, kDefaultKd = 30.0;

/// A contact link (Options::contact_links[index]) the scene cannot make a contact of: a caller that read the
/// list from a file names the entry.
class ContactLinkError : public std::invalid_argument {
 public:
  ContactLinkError(const std::string& what, std::size_t index) : std::invalid_argument(what), index_(index) {}
  std::size_t index() const { return index_; }

 private:
  std::size_t index_;
};

/// A diverging simulation: where and when.
class SimulationError : public std::runtime_error {
 public:
  SimulationError(const std::string& what, double time, std::string joint)
      : std::runtime_error(what), time_(time), joint_(std::move(joint)) {}
  double time() const { return time_; }
  const std::string& joint() const { return joint_; }

 private:
  double time_;
  std::string joint_;
};

class Simulator {
 public:
  using Vector6d = Eigen::Matrix<double, 6, 1>;

  /// The scene of `model_path`, a URDF or an MJCF file (.xml), loaded with `load` as the control model was;
  /// `control` is the model the controller uses: q, v and joint names must match it (checked). An MJCF
  /// robot keeps the file's own physics (geoms and their contact bits, joint ranges, damping, friction,
  /// armature; Options::armature and self_collision are the URDF scene's); its actuators, sensors,
  /// keyframes and floor planes are replaced by MoT's (its other world geoms stay).
  Simulator(const std::string& model_path, const model::LoadOptions& load, const Options& options,
            const model::ModelInterface& control);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// State q0 (size nq), at rest, time 0; the servo reference is q0 at zero velocity (motors: zero torque).
  void reset(const Eigen::Ref<const Eigen::VectorXd>& q0);
  /// Servos: the reference of the next control period (std::logic_error on torque actuation): joint positions q_ref (size nq, the joints' entries
  /// are used) at its start, moving at v_ref (size nv).
  void setReference(const Eigen::Ref<const Eigen::VectorXd>& q_ref, const Eigen::Ref<const Eigen::VectorXd>& v_ref);
  /// Torque actuation: the motors' torques for the next control period (size nv, the floating base's six
  /// entries ignored; saturated at ±effort by MuJoCo). Throws std::logic_error on servos,
  /// std::invalid_argument on a wrong size or NaN. No allocation.
  void setTorque(const Eigen::Ref<const Eigen::VectorXd>& tau);
  /// One control period (`substeps` physics steps). Throws SimulationError on divergence. No allocation.
  void step();

  double time() const { return time_; }
  double dt() const { return options_.dt; }
  /// Measured state (the sense step): the joints and the floating base's free joint.
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  /// Actuator torque of every velocity coordinate at the last physics step (floating base: 0), N m or N.
  const Eigen::VectorXd& jointTorque() const { return tau_; }
  /// The servo's position reference at the end of the last period (size nq).
  const Eigen::VectorXd& positionReference() const { return q_ref_end_; }

  int contacts() const { return static_cast<int>(contact_links_.size()); }
  const std::string& contactLink(int i) const { return contact_names_[static_cast<std::size_t>(i)]; }
  /// [f ; τ] the world exerts on contact link i (at its origin, in its frame; an MJCF site: the site's), N and N m.
  const Vector6d& contactWrench(int i) const { return wrenches_[static_cast<std::size_t>(i)]; }
  /// True when contact link i touches anything with a positive normal force.
  bool inContact(int i) const { return in_contact_[static_cast<std::size_t>(i)] != 0; }
  /// World pose of contact link i.
  const Eigen::Isometry3d& contactPose(int i) const { return poses_[static_cast<std::size_t>(i)]; }

  int forceTorqueSensors() const { return static_cast<int>(ft_names_.size()); }
  const std::string& forceTorqueSensorLink(int i) const { return ft_names_[static_cast<std::size_t>(i)]; }
  /// Sensor i's reading at the last physics step: the wrench [f ; τ] (N, N m) that the sensor link's side of
  /// the robot (the link and its subtree) exerts on its parent, in the link's frame at its origin: a force
  /// F pushing on a massless hand beyond the sensor reads [Rᵀ F ; …] (the convention of
  /// mot/tasks/velocity/cartesian_admittance.h). Includes the weight and inertia of the subtree.
  const Vector6d& forceTorque(int i) const { return ft_[static_cast<std::size_t>(i)]; }

  /// An external wrench on `link` (world axes, [f ; τ] about the link's origin, N and N m), applied from the
  /// next step() on until changed (MuJoCo's xfrc_applied on the link's body). Unknown links throw.
  void setExternalWrench(std::string_view link, const Vector6d& wrench);
  /// Removes every external wrench.
  void clearExternalWrenches();

  double groundHeight() const { return ground_height_; }
  /// The MJCF of the scene (with the ground at z = 0 before reset() places it).
  const std::string& mjcf() const { return mjcf_; }
  /// URDF mesh collisions left out (their file absent, or too flat for a hull).
  int skippedMeshes() const { return skipped_meshes_; }
  const mjModel_* mujocoModel() const { return m_; }
  const mjData_* mujocoData() const { return d_; }

 private:
  mjModel_* urdfScene(const std::string& path, const model::LoadOptions& load, const model::ModelInterface& control);
  mjModel_* mjcfScene(const std::string& path, const model::LoadOptions& load, const model::ModelInterface& control);
  void addActuators(mjSpec_* spec, const model::ModelInterface& control) const;
  void sense();
  void checkFinite(double t) const;
  [[noreturn]] void diverged(const std::string& why, int dof, double t) const;

  Options options_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::string mjcf_;
  int skipped_meshes_ = 0;
  int nq_ = 0, nv_ = 0, first_joint_v_ = 0, ground_geom_ = -1;
  double time_ = 0.0, ground_height_ = 0.0;
  bool ground_placed_ = false;
  Eigen::VectorXd q_, v_, tau_, q_ref_, v_ref_, q_ref_end_, kp_, kd_;
  std::vector<int> actuator_dof_, actuator_qpos_;  // per actuator
  std::vector<int> dof_joint_;                     // per dof: joint id
  std::vector<std::string> joint_names_;
  std::vector<int> contact_links_, contact_sites_, contact_group_, body_group_;  // contact_sites_: −1 for a body
  std::vector<std::string> contact_names_;
  std::vector<Vector6d> wrenches_;
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<char> in_contact_;
  std::vector<std::string> ft_names_;
  std::vector<int> ft_force_adr_, ft_torque_adr_;
  std::vector<Vector6d> ft_;
  std::vector<std::pair<int, Vector6d>> external_;  // body, world wrench about the body's origin
  int warnings_at_reset_[3] = {0, 0, 0};
};

}  // namespace mot::sim

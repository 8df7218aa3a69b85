#pragma once
// The MuJoCo backend of ModelInterface (MuJoCo 3, from its PyPI wheel: see cmake/mujoco_wheel.cmake).
//
// URDF files are not given to MuJoCo's own URDF importer: that importer fuses links attached by fixed
// joints, needs the mesh files, drops velocity limits and adds a free joint on its own. Instead the URDF
// is read with urdfdom and written as MJCF with one body per link (fixed-joint links included, so every
// link is a frame), inertials exactly as written (rotated into the link frame), no geometry, no MuJoCo
// joint limits (MoT's constraints own the limits). A link on a fixed joint carries no mass of its own: its
// inertial is merged into the moving link it rides on (as Pinocchio does), and an inertia MuJoCo would refuse
// is bounded to the nearest valid one with a warning (src/model/urdf_inertia.h).
// MJCF files are loaded by MuJoCo from their path (meshes, textures and includes relative to the file); the
// robot is the tree of the base body (LoadOptions::base), world objects (other free bodies, mocap bodies)
// are left out. Frames are the bodies, then the named sites (linkNames()).
//
// Conventions are those of ModelInterface; the floating base is MuJoCo's free joint:
//   q = [p (world) ; quaternion w x y z], v = [ṗ (world) ; ω (base frame)].
// Mimic joints (e.g. Panda's second finger) are independent degrees of freedom here.
// Lazy dynamics: update() runs kinematics and the CoM pass; the velocity pass (for J̇v, h, momentum) and the
// composite-inertia pass (for M and A_G) run on the first query that needs them.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mot/model/model_interface.h"

struct mjModel_;
struct mjData_;
struct mjSpec_;

namespace mot::model::mujoco {

/// What a physics simulation adds to the MJCF MoT writes from a URDF (used by mot/sim). The body tree, joint
/// order and inertials are those of the control model, so q and v have the same layout.
struct PhysicsMjcf {
  /// URDF <collision> boxes, cylinders, spheres, capsules and meshes become geoms. A mesh collides as its
  /// convex hull (MuJoCo's); one whose file is absent, or too flat for a hull, is skipped and counted.
  bool collision_geometry = true;
  /// The URDF's joint ranges are enforced by the physics (MuJoCo's `limited`, `range`), and its
  /// <dynamics damping friction> become MuJoCo's joint damping and frictionloss.
  bool joint_limits = true;
  bool joint_dynamics = true;
  /// contype / conaffinity of the robot's geoms (the world's are written by the caller).
  int robot_contype = 2, robot_conaffinity = 1;
  /// Geom friction (sliding, torsional, rolling) of the robot's geoms.
  double friction[3] = {1.0, 0.005, 0.0001};
  /// Joint armature (kg m², reflected motor inertia) on every 1-DoF joint; 0 for none.
  double armature = 0.0;
  /// Extra MJCF inside a link's body (e.g. a sole box), by link name; unknown names are an error.
  std::map<std::string, std::string> body_xml;
  /// Extra MJCF inside <worldbody> (ground, obstacles), after the robot.
  std::string worldbody_xml;
  /// Extra top-level MJCF after <worldbody> (option, actuator, sensor, contact).
  std::string tail_xml;
  /// Top-level MJCF before <worldbody> (option, default, size).
  std::string head_xml;
};

/// The physics MJCF of a URDF (see PhysicsMjcf); `skipped_meshes` receives the number of mesh collisions
/// left out. Throws std::invalid_argument like MujocoModel::fromUrdf.
std::string urdfToPhysicsMjcf(const std::string& urdf_path, const LoadOptions& options, const PhysicsMjcf& physics,
                              int* skipped_meshes = nullptr);
/// `s` with &, <, > and " escaped, for an MJCF attribute.
std::string xmlEscape(const std::string& s);
/// Loads MJCF text into a raw mjModel (MuJoCo's errors as std::invalid_argument naming `origin`). The caller
/// owns it (mj_deleteModel).
mjModel_* loadMjcfText(const std::string& xml, const std::string& origin);
/// The same without the exception: nullptr and MuJoCo's own message in `error` when it refuses the text.
/// Files the document includes may follow it, each after a line `<!-- mot file: NAME -->` (generatedMjcf).
mjModel_* compileMjcfText(const std::string& xml, std::string& error);
/// Loads the robot of an MJCF file (its meshdir, texturedir and includes relative to its folder, from any
/// working directory), without the world objects (see MujocoModel); `base` as LoadOptions::base.
mjModel_* loadMjcfFile(const std::string& path, const std::string& base = "");
/// The same robot as an editable MuJoCo spec (a simulator adds its ground, actuators and sensors to it).
/// The caller owns it (mj_deleteSpec).
mjSpec_* loadMjcfSpec(const std::string& path, const std::string& base = "");

class MujocoModel final : public ModelInterface {
 public:
  /// Loads a URDF (floating base if the file has a `floating` joint or options.floating_base is set).
  static std::shared_ptr<MujocoModel> fromUrdf(const std::string& path, const LoadOptions& options = {});
  /// Loads an MJCF file; a free joint on the first body is the floating base.
  static std::shared_ptr<MujocoModel> fromMjcf(const std::string& path, const LoadOptions& options = {});
  /// Loads MJCF text (tests, generated models).
  static std::shared_ptr<MujocoModel> fromMjcfString(const std::string& xml, const LoadOptions& options = {});
  ~MujocoModel() override;

  /// The underlying MuJoCo model and data (for benchmarks and advanced users; do not resize).
  const mjModel_* mujocoModel() const { return m_; }
  mjData_* mujocoData() const { return d_; }
  /// The MJCF text MoT generated from the URDF (empty for MJCF input). A tree more than 200 bodies deep
  /// continues in included files, which follow the document, each after a line `<!-- mot file: NAME -->`
  /// (MuJoCo's XML reader nests elements at most about 500 deep).
  const std::string& generatedMjcf() const { return mjcf_; }

  /// Number of MuJoCo warnings seen by this process (tests assert it does not change).
  static std::size_t warningCount();
  /// Text of the last MuJoCo warning.
  static std::string lastWarning();

 private:
  MujocoModel(mjModel_* m, std::string mjcf, const LoadOptions& options);
  static std::shared_ptr<MujocoModel> fromMjcfText(const std::string& xml, const std::string& origin,
                                                   std::string generated, const LoadOptions& options);

  std::unique_ptr<ModelInterface> doClone() const override;
  void doUpdate() override;
  void doPose(int link, Eigen::Isometry3d& world_T_link) const override;
  void doPointJacobian(int link, const Eigen::Vector3d& point_world, Eigen::Ref<Eigen::MatrixXd> J) const override;
  void doJdotTimesV(int link, Eigen::Ref<Vector6d> jdot_v) const override;
  void doCOM(Eigen::Ref<Eigen::Vector3d> com) const override;
  void doCOMJacobian(Eigen::Ref<Eigen::MatrixXd> J) const override;
  void doCOMJdotTimesV(Eigen::Ref<Eigen::Vector3d> jdot_v) const override;
  void doInertiaMatrix(Eigen::Ref<Eigen::MatrixXd> M) const override;
  void doNonlinearTerms(Eigen::Ref<Eigen::VectorXd> h) const override;
  void doCentroidalMomentumMatrix(Eigen::Ref<Eigen::MatrixXd> A) const override;
  void doNeutral(Eigen::Ref<Eigen::VectorXd> q) const override;
  void doIntegrate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                   Eigen::Ref<Eigen::VectorXd> q_out) const override;
  void doDifference(const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Ref<const Eigen::VectorXd>& q0,
                    Eigen::Ref<Eigen::VectorXd> v_out) const override;

  void build(const LoadOptions& options);
  void ensureVelocityPass() const;
  void ensureCompositeInertia() const;
  /// The body a frame (link id) rides on, and the frame's world position and orientation (row-major).
  int frameBody(int link) const { return link < m_nbody_ ? link : site_body_[static_cast<std::size_t>(link - m_nbody_)]; }
  const double* framePos(int link) const;
  const double* frameMat(int link) const;
  /// Classical acceleration (zero joint acceleration, no gravity) of a world point fixed to body b.
  Vector6d pointAcceleration(int body, const double* point) const;

  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  int m_nbody_ = 0;             // frames [0, nbody) are bodies, the rest named sites
  std::vector<int> site_body_;  // per site frame: its body
  std::vector<int> site_id_;    // per site frame: its MuJoCo site id
  std::string mjcf_;
  // SRDF force_torque_sensors joints that are not MuJoCo joints (URDF fixed joints): fromUrdf resolves them.
  std::vector<std::string> ft_pending_;
  mutable bool velocity_done_ = false, crb_done_ = false, bias_done_ = false;
  mutable RowMatrix jacp_, jacr_, mass_matrix_;  // MuJoCo's row-major outputs
  mutable Eigen::Matrix<double, 6, Eigen::Dynamic> cacc_;  // [α ; a] per body, at the c-frame point
  mutable Eigen::VectorXd bias_;
};

}  // namespace mot::model::mujoco

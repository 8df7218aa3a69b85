#pragma once
// ModelInterface: the robot model as MoT's tasks and constraints see it, independent of any rigid-body library.
//
// Conventions (SI units throughout):
//  - q (size nq) is the configuration, v (size nv) the velocity. On a floating base
//        q = [p (3, world) ; quaternion (4, w x y z, base orientation in world) ; joint positions]
//        v = [ṗ (3, base origin velocity, WORLD frame) ; ω (3, base angular velocity, BASE frame) ; joint velocities]
//    (MuJoCo's free-joint convention). Never add v to q: use integrate(q, v, dt) and difference(q1, q0).
//  - Jacobians are 6 x nv with rows [linear ; angular], expressed in the world frame (world-aligned, at the
//    link origin or at a point on the link) unless a base link is named, in which case they are expressed
//    in the base link's frame. Every Jacobian multiplies v as defined above.
//  - Every URDF link is a frame, links attached by fixed joints included; the URDF root link named "world"
//    (if any) is the world frame itself.
//  - Sizes are fixed at load time. Queries write into caller-provided storage (Eigen::Ref, Isometry3d) and
//    allocate nothing; they read the state given to the last update(). The model is not thread-safe:
//    queries use internal scratch buffers.
//
// Usage, once per control cycle:
//     model.setJointPosition(q); model.setJointVelocity(v); model.update();
//     model.getJacobian(link_id, J);   // link_id = model.linkId("l_sole"), resolved once
//
// Error policy: wrong sizes, NaN/Inf, unknown names throw std::invalid_argument naming the culprit, and leave
// the model's state untouched, so a failed call does not poison later ones.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "mot/common/shared_ref.h"
#include "mot/model/srdf.h"

namespace mot::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Options of a model file load (any backend).
struct LoadOptions {
  /// Adds a floating base (free joint) on the URDF root link when the file has none.
  bool floating_base = false;
  /// SRDF file (groups, chains, group states); empty for none.
  std::string srdf_path;
  /// MJCF: the body whose free joint is the floating base; empty: the first body with a free joint. Other
  /// free bodies and mocap bodies of the file are world objects, left out of the model (not in q, v, mass).
  std::string base;
};

// Owned by a std::shared_ptr (loadModel returns one): the tasks and constraints built on a model take it as a
// ModelRef and share its ownership (mot/common/shared_ref.h), so none can outlive it.
class ModelInterface {
 public:
  virtual ~ModelInterface() = default;
  ModelInterface(const ModelInterface&) = delete;
  ModelInterface& operator=(const ModelInterface&) = delete;

  // ---- sizes and names (constant after load) ----
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  /// Actuated degrees of freedom: nv minus the 6 of a floating base.
  int nu() const { return nv_ - (floating_base_ ? 6 : 0); }
  bool isFloatingBase() const { return floating_base_; }
  const std::string& name() const { return name_; }
  /// Every frame (URDF link). Index = link id.
  const std::vector<std::string>& linkNames() const { return link_names_; }
  /// Joints with degrees of freedom, in q/v order (the floating base joint first, if any).
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  /// Link id of a name; throws, suggesting the closest names, when unknown. Resolve once, outside the loop.
  int linkId(std::string_view link) const;
  /// Index in q / in v of the first coordinate of a joint; throws when unknown.
  int jointIndexQ(std::string_view joint) const;
  int jointIndexV(std::string_view joint) const;
  /// The same by joint number (jointNames() order, 0 ≤ j < jointNames().size()): no name search.
  int jointFirstQ(int j) const { return joint_q_index_[static_cast<std::size_t>(j)]; }
  int jointFirstV(int j) const { return joint_v_index_[static_cast<std::size_t>(j)]; }
  /// Name of velocity coordinate i: its joint's name; a floating base's six are base_x, base_y, base_z (world
  /// velocity of the base origin) and base_wx, base_wy, base_wz (angular velocity, base frame).
  const std::string& jointNameOfV(int i) const { return v_names_[static_cast<std::size_t>(i)]; }
  /// Names of the q coordinates (nq: a floating base's are base_x, base_y, base_z, base_qw, base_qx, base_qy,
  /// base_qz, then the joints) and of the v coordinates (nv, as jointNameOfV). A joint of several coordinates
  /// other than the base (an MJCF ball joint) is <joint>_0, <joint>_1, ...
  const std::vector<std::string>& qNames() const { return q_names_; }
  const std::vector<std::string>& vNames() const { return v_names_; }

  // ---- limits, from the URDF (floating-base coordinates unbounded) ----
  const Eigen::VectorXd& qMin() const { return q_min_; }  ///< nq, rad or m
  const Eigen::VectorXd& qMax() const { return q_max_; }  ///< nq
  const Eigen::VectorXd& vMax() const { return v_max_; }  ///< nv, rad/s or m/s (symmetric)
  const Eigen::VectorXd& effortMax() const { return effort_max_; }  ///< nv, N m or N (symmetric)
  /// Viscous joint damping (nv, N m s/rad or N s/m; the floating base's 0): the URDF's <dynamics damping>,
  /// MJCF's `damping`. The torque of a motion is M v̇ + h + D v (mot/dynamics/inverse_dynamics.h): a
  /// simulator (or a robot) with that damping needs D v more torque than h alone gives.
  const Eigen::VectorXd& jointDamping() const { return damping_; }
  /// SRDF groups, chains and group states (empty if none was given).
  const Srdf& srdf() const { return srdf_; }
  /// Force-torque sensor frames: the links of the SRDF group `force_torque_sensors`, i.e. the child link of
  /// each of its joints (COMAN's l_arm_ft_joint → l_arm_ft), then its links, in the group's order. Empty
  /// when the SRDF has no such group. A sensor measures the wrench between its link's side and the parent.
  const std::vector<std::string>& forceTorqueSensors() const { return ft_sensors_; }
  /// What loading the model files accepted with a warning, one line each, naming the file and line (an SRDF
  /// entry naming a link the URDF lacks, skipped; a URDF inertia bounded to a valid one). Also printed once.
  const std::vector<std::string>& loadWarnings() const { return load_warnings_; }

  // ---- state ----
  /// Sets q (size nq, finite, non-zero quaternion). Stored as given; takes effect at update().
  void setJointPosition(const Eigen::Ref<const Eigen::VectorXd>& q);
  /// Sets v (size nv, finite). Takes effect at update().
  void setJointVelocity(const Eigen::Ref<const Eigen::VectorXd>& v);
  const Eigen::VectorXd& getJointPosition() const { return q_; }
  const Eigen::VectorXd& getJointVelocity() const { return v_; }
  /// Computes kinematics (poses, Jacobians, CoM, velocities) for the state set above. Dynamics quantities
  /// (mass matrix, nonlinear terms, momentum) are computed on their first query after update().
  void update();

  // ---- kinematics ----
  void getPose(int link, Eigen::Isometry3d& world_T_link) const;
  /// Pose of `link` in the frame of `base`: base_T_link.
  void getPose(int link, int base, Eigen::Isometry3d& base_T_link) const;
  /// 6 x nv Jacobian of the link origin, world-aligned, rows [linear ; angular].
  void getJacobian(int link, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// 6 x nv Jacobian of the point `offset` (in the link frame) of the link, world-aligned.
  void getJacobian(int link, const Eigen::Vector3d& offset, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// 6 x nv Jacobian of the pose of `link` relative to `base`, expressed in the base frame:
  /// d/dt (base_p_link) and the angular velocity of link relative to base, both in base coordinates.
  void getRelativeJacobian(int link, int base, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// Twist [linear ; angular] of the link origin in the world frame (= J v).
  void getTwist(int link, Eigen::Ref<Vector6d> twist) const;
  /// Twist of `link` relative to `base`, in the base frame (= J_rel v).
  void getRelativeTwist(int link, int base, Eigen::Ref<Vector6d> twist) const;
  /// J̇ v of the link origin, world-aligned [linear ; angular]: the classical acceleration at zero joint
  /// acceleration (no gravity), so that a = J v̇ + J̇ v.
  void getJdotTimesV(int link, Eigen::Ref<Vector6d> jdot_v) const;

  // ---- centre of mass ----
  double getMass() const { return mass_; }
  void getCOM(Eigen::Ref<Eigen::Vector3d> com) const;
  /// 3 x nv.
  void getCOMJacobian(Eigen::Ref<Eigen::MatrixXd> J) const;
  void getCOMVelocity(Eigen::Ref<Eigen::Vector3d> com_velocity) const;
  /// J̇_com v (CoM acceleration at zero joint acceleration).
  void getCOMJdotTimesV(Eigen::Ref<Eigen::Vector3d> jdot_v) const;

  // ---- dynamics ----
  /// Joint-space inertia matrix M(q), nv x nv.
  void getInertiaMatrix(Eigen::Ref<Eigen::MatrixXd> M) const;
  /// h(q, v) = C(q, v) v + g(q), so that M v̇ + h = τ (size nv).
  void getNonlinearTerms(Eigen::Ref<Eigen::VectorXd> h) const;
  /// g(q) = ∂U/∂q, the generalized gravity forces (size nv).
  void getGravity(Eigen::Ref<Eigen::VectorXd> g) const;
  /// Centroidal momentum matrix A_G (6 x nv): [linear momentum ; angular momentum about the CoM] = A_G v,
  /// world-aligned.
  void getCentroidalMomentumMatrix(Eigen::Ref<Eigen::MatrixXd> A) const;
  void getCentroidalMomentum(Eigen::Ref<Vector6d> h) const;
  /// Gravity vector of the model (world frame), m/s².
  const Eigen::Vector3d& gravityVector() const { return gravity_; }

  // ---- configuration space ----
  /// Neutral configuration (zero joints; the floating base where the file puts it).
  void neutral(Eigen::Ref<Eigen::VectorXd> q) const;
  /// q ⊕ v·dt on the model's manifold (quaternion normalised).
  void integrate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                 Eigen::Ref<Eigen::VectorXd> q_out) const;
  /// v such that integrate(q0, v, 1) = q1 (size nv).
  void difference(const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Ref<const Eigen::VectorXd>& q0,
                  Eigen::Ref<Eigen::VectorXd> v_out) const;

  /// An independent copy of this model: the same robot, limits, SRDF and state (q, v; updated if this one is),
  /// without reading or compiling the file again (a MuJoCo compile costs milliseconds, a copy microseconds):
  /// for a caller that needs many models of one file, e.g. the problem-file fuzzer, one per input. Owned by a
  /// shared_ptr, as loadModel's, so tasks take it.
  std::shared_ptr<ModelInterface> clone() const;

  // ---- name-based conveniences (resolve the name on every call: not for the control loop) ----
  Eigen::Isometry3d getPose(std::string_view link) const;
  Eigen::Isometry3d getPose(std::string_view link, std::string_view base) const;
  Eigen::MatrixXd getJacobian(std::string_view link) const;

 protected:
  ModelInterface() = default;

  // ---- what a backend implements (sizes and ids checked by the caller) ----
  /// A copy of the backend's model with initialize() done; clone() copies the rest (limits, SRDF, state).
  virtual std::unique_ptr<ModelInterface> doClone() const = 0;
  virtual void doUpdate() = 0;
  virtual void doPose(int link, Eigen::Isometry3d& world_T_link) const = 0;
  /// Jacobian of the world point `point_world` attached to `link`, world-aligned.
  virtual void doPointJacobian(int link, const Eigen::Vector3d& point_world, Eigen::Ref<Eigen::MatrixXd> J) const = 0;
  virtual void doJdotTimesV(int link, Eigen::Ref<Vector6d> jdot_v) const = 0;
  virtual void doCOM(Eigen::Ref<Eigen::Vector3d> com) const = 0;
  virtual void doCOMJacobian(Eigen::Ref<Eigen::MatrixXd> J) const = 0;
  virtual void doCOMJdotTimesV(Eigen::Ref<Eigen::Vector3d> jdot_v) const = 0;
  virtual void doInertiaMatrix(Eigen::Ref<Eigen::MatrixXd> M) const = 0;
  virtual void doNonlinearTerms(Eigen::Ref<Eigen::VectorXd> h) const = 0;
  virtual void doCentroidalMomentumMatrix(Eigen::Ref<Eigen::MatrixXd> A) const = 0;
  virtual void doNeutral(Eigen::Ref<Eigen::VectorXd> q) const = 0;
  virtual void doIntegrate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                           double dt, Eigen::Ref<Eigen::VectorXd> q_out) const = 0;
  virtual void doDifference(const Eigen::Ref<const Eigen::VectorXd>& q1, const Eigen::Ref<const Eigen::VectorXd>& q0,
                            Eigen::Ref<Eigen::VectorXd> v_out) const = 0;

  /// Called by a backend's constructor once names and sizes are known: sizes the state and the limits
  /// (unbounded until set) and checks consistency.
  void initialize(std::string name, bool floating_base, int nq, int nv, std::vector<std::string> link_names,
                  std::vector<std::string> joint_names, std::vector<int> joint_q_index, std::vector<int> joint_v_index,
                  double mass, const Eigen::Vector3d& gravity);

  Eigen::VectorXd q_min_, q_max_, v_max_, effort_max_, damping_;
  Srdf srdf_;
  std::vector<std::string> ft_sensors_;
  std::vector<std::string> load_warnings_;
  /// Records a load warning (loadWarnings()) and prints it once (mot::warn).
  void addLoadWarning(const std::string& text);
  /// Keeps `srdf` (parsed from `path`) without what names a link this model lacks: group links and chains,
  /// disabled collision pairs; group states of unknown groups. Each skip is a load warning (srdfdom's policy).
  void adoptSrdf(Srdf srdf, const std::string& path);

 private:
  void checkUpdated(const char* what) const;
  void checkLink(int link, const char* what) const;
  void checkMatrix(const Eigen::Ref<Eigen::MatrixXd>& M, int rows, int cols, const char* what) const;
  void checkVector(const Eigen::Ref<const Eigen::VectorXd>& x, int size, const char* what) const;

  std::string name_;
  bool floating_base_ = false;
  int nq_ = 0, nv_ = 0;
  double mass_ = 0;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
  std::vector<std::string> link_names_, joint_names_;
  std::vector<int> joint_q_index_, joint_v_index_, v_to_joint_;
  std::vector<std::string> q_names_, v_names_;
  Eigen::VectorXd q_, v_;
  bool updated_ = false;
  mutable Eigen::MatrixXd J_scratch_a_, J_scratch_b_;  // 6 x nv, for relative Jacobians and twists
};

/// A configuration by names: `start` (default: neutral) with the named coordinates set, e.g.
/// qOf(model, {{"LKneeSag", 1.0}}). Names are those of qNames() (a joint's name for a 1-DoF joint); an unknown
/// name throws with the closest names. Not for the control loop (it allocates).
Eigen::VectorXd qOf(const ModelInterface& model, const std::vector<std::pair<std::string, double>>& values);
Eigen::VectorXd qOf(const ModelInterface& model, const std::vector<std::pair<std::string, double>>& values,
                    const Eigen::Ref<const Eigen::VectorXd>& start);
/// A velocity by names (vNames()): zero except the named coordinates.
Eigen::VectorXd vOf(const ModelInterface& model, const std::vector<std::pair<std::string, double>>& values);
/// The value of one named coordinate of q (qNames()) or of v (vNames()).
double qAt(const ModelInterface& model, const Eigen::Ref<const Eigen::VectorXd>& q, std::string_view name);
double vAt(const ModelInterface& model, const Eigen::Ref<const Eigen::VectorXd>& v, std::string_view name);

/// What tasks, constraints and Contacts take: a model that they share the ownership of, never null.
using ModelRef = SharedRef<const ModelInterface>;

/// Loads a model with the default backend (MuJoCo). `path` is a URDF (.urdf) or MJCF (.xml) file.
std::shared_ptr<ModelInterface> loadModel(const std::string& path, const LoadOptions& options = {});

}  // namespace mot::model

#pragma once
// Task: one objective of the hierarchy, a weighted linear least-squares term in the variable x (size n):
//
//     cost(x) = ½ ‖A x − b‖²_W  (+ cᵀ x when the task has a linear term)        A: r x n, b: r, W: r x r
//
// Convention for velocity tasks (x = v, the joint velocity of the model, rad/s or m/s, see
// mot/model/model_interface.h): references are PER SECOND, not per sample,
//
//     b = ẋ_ref + λ e        e = x_ref − x_actual (the task's error), λ in 1/s (the gain),
//
// so that, with the task solved exactly, the error decays as ė = −λ e whatever the control period dt.
// Integrate with model.integrate(q, v, dt); λ·dt ≤ 1 keeps the discrete loop monotone (λ = 1/dt is deadbeat).
//
// The base class does the bookkeeping for every task (weight, gain storage, active flag, joint masks, cost);
// a derived task only fills A_ and b_ (and c_) in computeAB(). Sizes are fixed in the constructor: update()
// never resizes and never allocates.
//
// Order of a control cycle: the user owns the model and calls model.update() first; then task.update() (or,
// for a whole hierarchy, AutoStack::update(), which updates every task and constraint exactly once).
#include <Eigen/Core>
#include <concepts>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mot/common/blocks.h"

namespace mot::tasks {

/// A point a task drives (a CoM, a point of a link): where it is and where it is asked to be, m, in `frame`
/// (−1: the world; else the base link's id of a relative Cartesian task). The point's coordinates are the
/// task's rows 0, 1, 2.
struct TrackedPoint {
  Eigen::Vector3d actual;
  Eigen::Vector3d reference;
  int frame = -1;
  int link = -1;  ///< the link whose point it is; −1: the centre of mass
};

/// What a task reads each cycle besides the model's state; the loop feeds it with Task::setSensed().
struct Sensor {
  enum class Kind {
    None,
    ForceTorque,          ///< 6: the wrench [f; τ] at `link`'s force-torque sensor, in its frame (N, N m)
    JointTorque,          ///< nv: what the joints' torque sensors read (N m)
    ExternalJointTorque,  ///< nv: the estimate of the external torques, h − τ_measured (N m)
  };
  Kind kind = Kind::None;
  int link = -1;     ///< ForceTorque: the sensor's link id
  std::string link_name;
};

class Task {
 public:
  using Ptr = std::shared_ptr<Task>;

  /// A task of `rows` rows on `n` variables, weight identity, gain 1/s, active, every variable enabled.
  Task(std::string name, int rows, int n, bool has_linear_term = false);
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  const std::string& name() const { return name_; }
  /// The blocks of x this task acts on, in column order (mot/common/blocks.h): [v (nv)] for every velocity
  /// task; empty: all of x, whatever the problem's layout (a generic task: Constant). A layout places a task
  /// that declares blocks (mot/stack/layout.h).
  const Blocks& blocks() const { return blocks_; }
  int rows() const { return static_cast<int>(A_.rows()); }
  int n() const { return static_cast<int>(A_.cols()); }

  /// Updates the task and, first, every task it is built from (Aggregated, SubTask): call after model.update().
  void update();
  /// Recomputes this node only, assuming the tasks it is built from are up to date. AutoStack calls it once
  /// per task per cycle, children first; a user holding a single task calls update().
  void updateNode();
  /// The tasks this one is built from (empty for a leaf).
  virtual const std::vector<Ptr>& children() const;
  /// What row `row` of A measures: "base_x" for the dynamics' rows, "z" for a CoM's, the row's index by
  /// default. Diagnostics name a task turned constraint (TaskToConstraint) row by row with it.
  virtual std::string rowLabel(int row) const;

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& b() const { return b_; }
  /// Weight used in the cost (r x r, symmetric positive semi-definite).
  const Eigen::MatrixXd& W() const { return W_; }
  /// Linear term (size n), or an empty vector when the task has none.
  const Eigen::VectorXd& c() const { return c_; }
  bool hasLinearTerm() const { return c_.size() > 0; }

  /// W = w·I (w ≥ 0).
  void setWeight(double w);
  /// W = M (r x r, symmetric positive semi-definite; checked: throws std::invalid_argument).
  void setWeight(const Eigen::Ref<const Eigen::MatrixXd>& M);
  /// The weight the user set (equal to W() for a leaf task; see Aggregated for composites).
  const Eigen::MatrixXd& userWeight() const { return W_user_; }

  /// Gain λ (1/s for velocity tasks; ≥ 0).
  double lambda() const { return lambda_; }
  void setLambda(double lambda);

  /// An inactive task keeps its size but has A = 0, b = 0, c = 0: it no longer acts on the solution.
  void setActive(bool active) { active_ = active; }
  bool isActive() const { return active_; }

  /// mask[i] = false zeroes column i of A (and c[i]): the task no longer uses variable i. Size n.
  void setActiveJointsMask(const std::vector<bool>& mask);
  const std::vector<bool>& activeJointsMask() const { return mask_; }

  /// ½ ‖A x − b‖²_W + cᵀx with the A, b of the last update (no allocation).
  double computeCost(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// The after-solve hook: the x the caller applied this cycle (the solution, or the safe fallback after a
  /// failed solve). AutoStack::afterSolve() calls it once per cycle on every task of the stack; a task with
  /// memory (MinimumAcceleration) keeps what it needs for its next update. Default: nothing. No allocation.
  virtual void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x);

  // ---- What logs, replays and problem files read of a task (the solve reads none of it) ----
  // Defaults: nothing to report. The interfaces are generic so that mot/io never asks a task for its type.

  /// The error e this task drives to zero, one entry per row (rows() of them): a tracking task's (Cartesian,
  /// CoM, Postural, Gaze; a SubTask's are its rows of its task's, a placed task's its task's); empty for a
  /// task without one (a regularization, a wrench). No allocation.
  virtual Eigen::Ref<const Eigen::VectorXd> trackingError() const;
  /// The point this task drives, for a task that drives one (CoM, Cartesian; a SubTask of one that keeps
  /// some of rows 0–2), at the last update. No allocation.
  virtual std::optional<TrackedPoint> trackedPoint() const;
  /// Moves the reference of a task that has a trackedPoint(): position p (m), velocity (m/s) and, for the
  /// acceleration family, acceleration (m/s²) feed-forwards, in the point's frame; a Cartesian task keeps
  /// its orientation reference and asks for no angular velocity. Throws std::logic_error for other tasks.
  virtual void setPointReference(const Eigen::Vector3d& p, const Eigen::Vector3d& velocity,
                                 const Eigen::Vector3d& acceleration);
  /// The sensor this task reads each cycle (an admittance's), and the value read (its Sensor::Kind's size;
  /// a task that reads none throws std::logic_error). No allocation.
  virtual Sensor sensor() const;
  virtual void setSensed(const Eigen::Ref<const Eigen::VectorXd>& value);
  /// What a log records of this task beyond its cost, error and point (an admittance's wrench, or how far it
  /// has yielded): the names once, then each cycle's values (size of the names). No allocation in signals().
  virtual std::vector<std::string> signalNames() const;
  virtual void signals(Eigen::Ref<Eigen::VectorXd> out) const;
  /// Whether this task ties q̈ and the contact wrenches by the floating base's equations of motion
  /// (acceleration::DynamicFeasibility): an inverse-dynamics stack needs one such task or constraint.
  virtual bool tiesDynamics() const { return false; }
  /// The expression this node stands for, its children written by `label` ("w * a", "a + b", "a % [0, 1]"
  /// for the composites); name() for a leaf. Diagnostics and problem files' level labels.
  virtual std::string expression(const std::function<std::string(const Task&)>& label) const;

 protected:
  /// Shares the ownership of what this references (its model, its Contacts: mot/common/shared_ref.h), at
  /// construction, so that it cannot outlive them.
  void keepAlive(std::shared_ptr<const void> owner) { owners_.push_back(std::move(owner)); }

  /// Fills A_ (r x n) and b_ (r), and c_ (n) when the task has a linear term. Never resize them.
  virtual void computeAB() = 0;
  /// For composites (Aggregated, SubTask): W_ = S·inner·S with S = W_user^½ (so a scalar user weight w gives
  /// w·inner, and a diagonal one scales rows). Allocation-free.
  void composeWeight(const Eigen::MatrixXd& inner);
  /// Factor applied to the children's linear terms: w for a scalar user weight w, 1 for a matrix weight.
  double linearScale() const { return user_weight_scalar_ ? user_weight_value_ : 1.0; }
  /// Declares the blocks of x that the columns act on (their sizes must add up to n; throws otherwise).
  void setBlocks(Blocks blocks);
  /// Composites set this so that setWeight() does not overwrite W_ (they compose it in computeAB()).
  bool composite_ = false;

  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
  Eigen::MatrixXd W_;       ///< effective weight (what the cost and the solver use)
  Eigen::MatrixXd W_user_;  ///< weight set by the user
  Eigen::VectorXd c_;
  double lambda_ = 1.0;

 private:
  std::vector<std::shared_ptr<const void>> owners_;
  void applyMask();
  void setUserWeight(const Eigen::Ref<const Eigen::MatrixXd>& M, bool scalar, double value);

  std::string name_;
  Blocks blocks_;
  bool active_ = true;
  bool masked_ = false;
  std::vector<bool> mask_;
  mutable Eigen::VectorXd residual_, weighted_residual_;  // scratch for computeCost
  bool user_weight_scalar_ = true;
  double user_weight_value_ = 1.0;
  Eigen::MatrixXd weight_sqrt_, weight_scratch_;  // S = W_user^½ and S·inner, for composites
};

}  // namespace mot::tasks

namespace mot::tasks {
/// Anything that converts to Task::Ptr (std::shared_ptr of any task type): what the operators accept.
template <class T>
concept TaskPointer = std::convertible_to<const T&, Task::Ptr>;
}  // namespace mot::tasks

#pragma once
// Constraint: linear inequalities on the variable x (size n), of two kinds, either or both:
//
//     bounds:        lower ≤ x ≤ upper            (size n; ±∞ marks a free side)
//     general rows:  lA ≤ A x ≤ uA                (A: m x n; lA = uA for an equality)
//
// For velocity constraints x = v (rad/s or m/s), and a constraint on a position over one control period dt
// uses a first-order prediction q(t+dt) ≈ q ⊕ v·dt (see each header).
//
// Like tasks, sizes are fixed in the constructor and update() never allocates. The user updates the model
// first; AutoStack::update() updates each constraint exactly once per cycle (children first).
// An inactive constraint keeps its size, with every side at ±∞ (and A = 0): it no longer restricts x.
#include <Eigen/Core>
#include <concepts>
#include <memory>
#include <string>
#include <vector>

#include "mot/common/blocks.h"
#include "mot/tasks/task.h"

namespace mot::constraints {

class Constraint {
 public:
  using Ptr = std::shared_ptr<Constraint>;

  /// `n` variables, `rows` general rows (0 for a pure bound), bounds on x when `has_bounds`.
  /// Everything starts unbounded (±∞, A = 0).
  Constraint(std::string name, int n, int rows, bool has_bounds);
  virtual ~Constraint() = default;
  Constraint(const Constraint&) = delete;
  Constraint& operator=(const Constraint&) = delete;

  const std::string& name() const { return name_; }
  int n() const { return n_; }
  /// The blocks of x this constraint acts on, as Task::blocks(); empty: all of x.
  const Blocks& blocks() const { return blocks_; }
  /// Number of general rows (A).
  int rows() const { return static_cast<int>(A_.rows()); }
  bool hasBounds() const { return lower_.size() > 0; }

  /// Updates this constraint and, first, everything it is built from. Call after model.update().
  void update();
  /// Recomputes this node only (children assumed up to date): AutoStack calls it once per cycle.
  void updateNode();
  virtual const std::vector<Ptr>& childConstraints() const;
  virtual const std::vector<tasks::Task::Ptr>& childTasks() const;

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& lowerA() const { return lA_; }
  const Eigen::VectorXd& upperA() const { return uA_; }
  /// Size n, or empty when the constraint has no bounds.
  const Eigen::VectorXd& lowerBound() const { return lower_; }
  const Eigen::VectorXd& upperBound() const { return upper_; }

  void setActive(bool active) { active_ = active; }
  bool isActive() const { return active_; }

  /// Largest violation of the last update's constraint by x (0 when satisfied). No allocation.
  double violation(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// A name for general row `row`, for diagnostics ("FrictionCones[l_sole].fx+"): the constraint's name and
  /// the row, unless the constraint knows better. Aggregates and sub-constraints pass their children's names
  /// on. Bounds are named by the reporter after the variable they bound. Allocates (diagnostics only).
  virtual std::string rowName(int row) const;
  /// What general row `row` constrains at the last update, as a stable index in [0, rowSubjects()): the row
  /// itself by default. A CollisionDamper's rows hold the closest pairs of the cycle, which move between
  /// rows, so its subject is the pair (−1: a row unused this cycle). Run summaries count by subject, so that
  /// a count belongs to one pair over the whole run. No allocation.
  virtual int rowSubject(int row) const { return row; }
  virtual int rowSubjects() const { return rows(); }
  /// A subject's name: rowName(subject) by default (diagnostics only; allocates).
  virtual std::string subjectName(int subject) const { return rowName(subject); }

  /// The after-solve hook, as Task::afterSolve: the x applied this cycle, for constraints with memory
  /// (AccelerationLimits, JerkLimits). AutoStack::afterSolve() calls it once per cycle. Default: nothing.
  virtual void afterSolve(const Eigen::Ref<const Eigen::VectorXd>& x);

  // ---- What logs and loops read of a constraint (the solve reads none of it; defaults: nothing) ----

  /// What a log records of this constraint beyond its margin (a collision constraint's smallest distance, a
  /// torque limit's load): the names once, then this cycle's values at x (this constraint's x; size of the
  /// names). No allocation in signals().
  virtual std::vector<std::string> signalNames() const;
  virtual void signals(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> out) const;
  /// The links whose external wrenches this constraint reads (velocity::TorqueLimits), in order; the loop
  /// sets wrench i each cycle with setExternalWrench (world axes, about the link's origin, N and N m).
  virtual const std::vector<std::string>& externalWrenchLinks() const;
  virtual void setExternalWrench(int i, const Eigen::Matrix<double, 6, 1>& wrench);
  /// Whether this constraint ties q̈ and the contact wrenches by the equations of motion (a TorqueLimits on a
  /// fixed base, whose torques are all actuated), as Task::tiesDynamics.
  virtual bool tiesDynamics() const { return false; }

 protected:
  /// Shares the ownership of what this references (its model, its Contacts: mot/common/shared_ref.h), at
  /// construction, so that it cannot outlive them.
  void keepAlive(std::shared_ptr<const void> owner) { owners_.push_back(std::move(owner)); }

  /// Fills A_, lA_, uA_ and/or lower_, upper_ (never resizes them).
  virtual void computeConstraint() = 0;
  /// Declares the blocks of x that the columns act on (their sizes must add up to n; throws otherwise).
  void setBlocks(Blocks blocks);
  /// Called by update() instead, while inactive (the rows already unbounded): a constraint that also measures
  /// something (a collision constraint's distances) keeps measuring. Default: nothing.
  virtual void whileInactive() {}

  Eigen::MatrixXd A_;
  Eigen::VectorXd lA_, uA_;
  Eigen::VectorXd lower_, upper_;

 private:
  std::vector<std::shared_ptr<const void>> owners_;
  void deactivate();

  std::string name_;
  Blocks blocks_;
  int n_ = 0;
  bool active_ = true;
};

/// Anything that converts to Constraint::Ptr.
template <class T>
concept ConstraintPointer = std::convertible_to<const T&, Constraint::Ptr>;

}  // namespace mot::constraints

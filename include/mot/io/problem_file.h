#pragma once
// YAML problem files: one file describes a whole control problem — model, contacts, named tasks and
// constraints, the stack as one Math-of-Tasks expression, the solver, and a run — and loadProblem() builds it:
//
//     auto p = mot::io::loadProblem("examples/squat.yaml");
//     Eigen::VectorXd v;
//     p.model().setJointPosition(q);
//     const auto cycle = p.step(v);   // model.update(), then AutoStack::step with the file's solver: update,
//                                     // solve, the safe fallback on failure, the after-solve hooks
//
// update() and solve() are step()'s halves for a single look at the problem (mot solve): a loop that calls
// them calls p.autoStack().afterSolve(status, v) too, once per cycle (see mot/stack/auto_stack.h).
//
// The returned LoadedProblem owns everything (model, contacts, tasks, constraints, AutoStack, solver); its
// tasks share the model's and the contacts' ownership, so one taken out of it stays valid. Movable, not copyable.
//
// ---- Schema (keys not listed are rejected, with the closest valid key suggested) -------------------------
//
//   model:                                   required
//     urdf: PATH | mjcf: PATH                one of them (relative to the YAML file): a URDF, or an MJCF
//                                            .xml for MuJoCo 3 (world objects left out; mot sim keeps its
//                                            physics, see mot/sim/simulator.h)
//     base: BODY                             MJCF: the robot's free-floating body (default the first)
//     srdf: PATH                             optional, relative to the YAML file
//     floating_base: BOOL                    default false (adds a free joint when the URDF has none)
//     initial_configuration:                 optional joint name -> value (rad or m); others at neutral.
//       LKneeSag: 0.4                        a multi-coordinate joint (the free joint) takes a list of its
//                                            nq coordinates ([x, y, z, qw, qx, qy, qz])
//   variables: velocity | forces | inverse_dynamics     x's layout (mot/stack/layout.h); default: forces with
//                                            a contacts section, velocity without. inverse_dynamics: x =
//                                            [qddot (nv) ; wrench:<link> per contact], every task and
//                                            constraint placed at its blocks (needs contacts)
//   contacts:                                present = a FORCE problem (x = stacked contact wrenches,
//     links: [l_sole, r_sole]                mot/force/contacts.h), or the wrench blocks of inverse
//     type: surface | point                  dynamics; absent = a VELOCITY problem (x = v). Default surface
//   tasks:                                   NAME: {type: TYPE, ...}; names are what the stack uses
//     LFoot: {type: Cartesian, link: l_sole, lambda: 50}
//   constraints:                             NAME: {type: TYPE, ...}
//     JointLimits: {type: JointLimits}
//   stack: "(LFoot + RFoot) / CoM / Posture << JointLimits"     mot/io/stack_expression.h
//   solver: {type: iHQP | eHQP, ...}         default iHQP
//     iHQP: regularization (1e-8), rank_tolerance (1e-9), max_iterations (1000), warm_start (true),
//           feasibility_tolerance (1e-9)                                     see mot/solvers/ihqp.h
//     eHQP: rank_tolerance (1e-9), damping (0)                               see mot/solvers/ehqp.h
//   sim:                                     optional (mot sim; mot/sim/simulator.h, mot/io/sim_run.h)
//     substeps: 2                            physics steps per control period
//     model_state: measured | reference      the model's configuration each cycle: the simulator's
//                                            measured state (default; the "sense" step), or the IK's
//                                            integrated reference (the servos then only follow it)
//     contacts: [l_sole, r_sole]             links whose wrench, slip and lift-off are reported
//     foot_size: [0.2, 0.1]                  optional: a box of these x, y extents under each contact link
//     foot_thickness: 0.02                   m
//     kp: 3000 | {default: 3000, left_arm: 300, LWrj1: 100}   servo stiffness (N m/rad) per joint or SRDF
//                                            group (its joints and chains; a joint's own entry wins);
//                                            kd: 30 | {...} (N m s/rad)
//     armature: 0.01                         kg m² per joint;   friction: 1 (robot geoms)
//     self_collision: false                  max_velocity: 100 (rad/s: beyond = diverged)
//     fall: {height_ratio: 0.5, tilt: 0.6, stop: true}   a fall: the base's height above the ground below
//                                            height_ratio × its initial one, or its z axis tilted beyond
//                                            `tilt` rad from the initial; `stop` ends the run there
//   world:                                   optional (mot sim): the environment
//     ground: {height: auto | NUMBER, friction: 1}        `ground: false` for none; auto = the robot's
//                                            lowest point at the initial configuration. Default: a
//                                            ground under a floating base, none under a fixed one
//     boxes:  [{name: rock, size: [x, y, z], position: [3], rpy: [3] | orientation: [w, x, y, z], friction}]
//     planes: [{name, position: [3], rpy | orientation, friction}]   (the plane is the pose's xy-plane)
//   run:                                     optional (mot run, mot sim)
//     dt: 0.001                              s, the control period (also JointLimits' dt by default)
//     duration: 5                            s; the run has round(duration/dt) + 1 cycles, t = k dt
//     trajectories:                          mot/io/reference_trajectory.h
//       - {task: CoM, offset: [0, 0, -0.2], start: 0, duration: 4, profile: minimum_jerk}
//     external_wrenches:                     pushes on the robot: mot sim applies them to MuJoCo's bodies (the
//                                            force-torque sensors then feel them); mot run gives the admittance
//                                            tasks what ideal sensors would read (mot/io/run.h)
//       - {link: l_arm_ft, force: [10, 0, 0], torque: [0, 0, 0], start: 0.5, duration: 1}
//                                            world axes, about the link's origin (N, N m); duration .inf
//
// The task and constraint types, per family, each with its keys (units, defaults): docs/problem_file_types.md,
// generated from the loader's own tables (mot/io/schema.h: problemTypes(); `mot schema` prints it).
//
// Errors: every problem in the file throws mot::io::FileError (a std::invalid_argument) naming the FILE, the
// LINE and column, and the KEY (e.g. `tasks.LFoot.link`), with the closest names for an unknown name.
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"
#include "mot/io/file_error.h"
#include "mot/io/reference_trajectory.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"
#include "mot/solvers/make_solver.h"
#include "mot/solvers/problem.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/diagnostics.h"
#include "mot/stack/layout.h"
#include "mot/tasks/task.h"

namespace mot::io {

/// x's layout (the file's `variables:`): v, the contact wrenches, or [qddot ; wrenches] (mot/stack/layout.h).
enum class Variables { Velocity, Forces, InverseDynamics };

/// A wrench on a link during [start, start + duration): world axes, [f ; τ] about the link's origin (N, N m).
struct ExternalWrench {
  std::string link;
  model::Vector6d wrench = model::Vector6d::Zero();
  double start = 0.0, duration = std::numeric_limits<double>::infinity();
  bool activeAt(double t) const { return t >= start && t < start + duration; }
};

/// The `run` section.
struct RunSettings {
  bool present = false;   ///< the file has a `run` section
  double dt = 0.001;      ///< s
  double duration = 1.0;  ///< s
  std::vector<Ramp> trajectories;
  std::vector<ExternalWrench> external_wrenches;
  /// Number of control cycles: round(duration / dt) + 1 (t = 0, dt, …, duration).
  int cycles() const;
};

/// The `sim` and `world` sections (mot sim).
struct SimSettings {
  bool present = false;  ///< the file has a `sim` section
  enum class ModelState { Measured, Reference } model_state = ModelState::Measured;
  sim::Options options;  ///< dt is run.dt
  double fall_height_ratio = 0.5, fall_tilt = 0.6;
  bool stop_on_fall = true;
  /// Where the file lists each of options.contact_links (the simulator's refusal of one names it).
  struct Location {
    int line = 0, column = 0;
    std::string key;
  };
  std::vector<Location> contact_locations;
};

/// Overrides applied while loading (the `mot` command's --solver and --stack).
struct LoadOverrides {
  /// A solver by the name a file's `solver: type:` uses (mot::solvers::solverNames(): "iHQP", "eHQP"); the
  /// file's options of another solver are then left out. An unknown name throws, naming the known ones.
  std::optional<std::string> solver;
  std::optional<std::string> stack;
  /// Loads the file's model: called with the resolved model path and options (default: model::loadModel). A
  /// caller that loads many files naming one model can return clones of a model it loaded once
  /// (ModelInterface::clone): the fuzzer does, as a MuJoCo compile per file would dominate its time.
  std::function<std::shared_ptr<model::ModelInterface>(const std::string& path, const model::LoadOptions& options)>
      load_model;
};

class LoadedProblem {
 public:
  LoadedProblem(LoadedProblem&&) noexcept;
  LoadedProblem& operator=(LoadedProblem&&) noexcept;
  ~LoadedProblem();

  /// The file it was loaded from (as given).
  const std::string& path() const { return path_; }
  model::ModelInterface& model() { return *model_; }
  const model::ModelInterface& model() const { return *model_; }
  /// The model's shared ownership, for the tasks and constraints a caller adds on it.
  const std::shared_ptr<model::ModelInterface>& modelPtr() const { return model_; }
  /// Null for a velocity problem.
  std::shared_ptr<const force::Contacts> contacts() const { return contacts_; }
  Variables variables() const { return variables_; }
  /// "velocity", "forces" or "inverse_dynamics", as the file's `variables:` names them.
  const char* variablesName() const;
  /// x = the contact wrenches.
  bool isForceProblem() const { return variables_ == Variables::Forces; }
  /// x = [qddot ; wrenches]: every task and constraint placed at its blocks' columns (layout()).
  bool isInverseDynamics() const { return variables_ == Variables::InverseDynamics; }
  /// x's named blocks: what the stack's n columns are.
  const stack::Layout& layout() const { return layout_; }
  /// The configuration of the file (neutral plus `initial_configuration`); the model starts there.
  const Eigen::VectorXd& initialConfiguration() const { return q0_; }

  /// A task by the name in the file (the task itself, not its `indices` selection); throws with suggestions.
  tasks::Task::Ptr task(std::string_view name) const;
  constraints::Constraint::Ptr constraint(std::string_view name) const;
  /// What the stack uses under that name: the task, or its SubTask when the file gives `indices` (placed at
  /// its blocks' columns in an inverse-dynamics problem: n = layout().n()).
  tasks::Task::Ptr taskNode(std::string_view name) const;
  /// The same for a constraint (its SubConstraint, placed): what a solution x of the stack is checked against.
  constraints::Constraint::Ptr constraintNode(std::string_view name) const;
  /// In file order.
  const std::vector<std::string>& taskNames() const { return task_names_; }
  const std::vector<std::string>& constraintNames() const { return constraint_names_; }

  stack::AutoStack& autoStack() { return *auto_stack_; }
  const stack::AutoStack& autoStack() const { return *auto_stack_; }
  const solvers::Problem& problem() const { return auto_stack_->problem(); }
  /// The stack expression as written, and a label per level ("LFoot + RFoot", "CoM", ...).
  const std::string& stackExpression() const { return stack_expression_; }
  const std::vector<std::string>& levelLabels() const { return level_labels_; }

  /// The solver's options as the file (and the overrides) gave them: their type is the solver's.
  const solvers::SolverOptions& solverOptions() const { return solver_options_; }
  const char* solverName() const { return solvers::solverName(solver_options_); }
  /// The file's solver, built for problem().
  solvers::HierarchicalSolver& solver() { return *solver_; }
  const solvers::HierarchicalSolver& solver() const { return *solver_; }
  const RunSettings& run() const { return run_; }
  const SimSettings& sim() const { return sim_; }
  /// The model file and how it was loaded (the simulator builds its scene from the same file).
  const std::string& modelPath() const { return model_path_; }
  const model::LoadOptions& loadOptions() const { return load_options_; }

  /// Sets the references of the run's trajectories at time t (s). Call before update().
  void setTime(double t);
  /// model.update() (the state the user set with model().setJointPosition, initially the file's
  /// configuration), then AutoStack::update().
  void update();
  /// One control cycle on the model's state: model.update(), then autoStack().step(solver(), x) (update,
  /// solve, afterSolve). x is what to apply. No allocation once x has size n.
  stack::AutoStack::Cycle step(Eigen::VectorXd& x);
  /// One solve of the current problem (after update()). x is resized to n if needed. It does not call
  /// autoStack().afterSolve(): step() is the control cycle (see the usage above).
  solvers::Status solve(Eigen::VectorXd& x);
  /// Re-initialises the solver's workspace (drops its warm start), e.g. before an independent solve.
  void resetSolver();
  /// Per level, after solve(x) returned `status`: status, cost, attained, the rows that block it and, for an
  /// Infeasible level, the rows that conflict, all by name (mot/stack/diagnostics.h); the rows only when the
  /// solver has multipliers (iHQP; eHQP: status, cost and attainment per level). Bounds are named after the variables (the model's velocity coordinates, or <link>.fx … <link>.tz).
  std::vector<stack::LevelDiagnosis> diagnose(solvers::Status status, const Eigen::VectorXd& x) const;
  /// A name per variable: the model's velocity coordinates, <link>.fx … <link>.tz for a force problem, the
  /// layout's (qddot[LHipSag], …, wrench:l_sole[0], …) for inverse dynamics.
  std::vector<std::string> variableNames() const;

 private:
  friend LoadedProblem loadProblem(const std::string& path, const LoadOverrides& overrides);
  friend class ProblemLoader;  // problem_file.cpp: reads the file section by section into a LoadedProblem
  struct Impl;
  LoadedProblem();

  std::string path_;
  // Declaration order = construction order; destruction in reverse, so the model outlives every task.
  std::shared_ptr<model::ModelInterface> model_;
  std::shared_ptr<force::Contacts> contacts_;
  Variables variables_ = Variables::Velocity;
  stack::Layout layout_;
  Eigen::VectorXd q0_;
  std::vector<std::string> task_names_, constraint_names_;
  std::vector<tasks::Task::Ptr> tasks_, task_nodes_;
  std::vector<constraints::Constraint::Ptr> constraints_, constraint_nodes_;
  std::unique_ptr<stack::AutoStack> auto_stack_;
  std::string stack_expression_;
  std::vector<std::string> level_labels_;
  solvers::SolverOptions solver_options_;
  std::unique_ptr<solvers::HierarchicalSolver> solver_;
  RunSettings run_;
  SimSettings sim_;
  std::string model_path_;
  model::LoadOptions load_options_;
  std::unique_ptr<Impl> impl_;  // the solver and the trajectories' bookkeeping
};

/// Loads a problem file (throws FileError; see the schema above).
LoadedProblem loadProblem(const std::string& path, const LoadOverrides& overrides = {});

}  // namespace mot::io

#pragma once
// The task and constraint types a problem file may name: one table per family (velocity, force, acceleration)
// maps a type name to its header, summary, documented keys and builder, so an unknown type or key is reported
// with the closest valid names. The same tables are the public reference (mot/io/schema.h). Private to src/io.
#include <functional>
#include <string>
#include <vector>

#include "mot/constraints/constraint.h"
#include "mot/force/contacts.h"
#include "mot/io/schema.h"
#include "mot/model/model_interface.h"
#include "mot/sim/simulator.h"
#include "mot/tasks/task.h"
#include "yaml_reader.h"

namespace mot::io::detail {

struct BuildContext {
  SharedRef<model::ModelInterface> model;
  std::shared_ptr<const force::Contacts> contacts;  ///< null for a velocity problem
  const Eigen::VectorXd& q0;        ///< the initial configuration (the model's state while building)
  double dt;                        ///< run.dt, the default of the constraints that predict one period ahead
  bool has_dt;                      ///< whether the file gave run.dt
  /// A constraint defined earlier in the file, by the name at `at` (throws at `at` otherwise): for the
  /// constraints that yield to others (AccelerationLimits' `within`).
  std::function<constraints::Constraint::Ptr(const Reader& at)> earlier_constraint;
  const std::string& model_path;  ///< the model file (the collision constraints read its URDF geometry)
  const sim::World& world;        ///< the `world:` section's objects (CollisionAvoidance)
  bool acceleration = false;      ///< an inverse-dynamics problem (`variables: inverse_dynamics`): the
                                  ///< acceleration family, with the force family's wrench tasks and constraints
};

/// The velocity coordinates of an SRDF group's joints (its joints, its chains' and its subgroups'); empty for
/// an unknown group.
std::vector<int> groupJoints(const model::ModelInterface& model, const std::string& name, int depth = 0);
/// A per-joint value (size nv, finite, >= 0): one number for every coordinate, or {joint or SRDF group: value,
/// ..., default: value}; coordinates not named take `fallback` (a joint's own entry wins over its group's).
Eigen::VectorXd jointValues(const Reader& r, const model::ModelInterface& model, double fallback);

/// Keys every task (constraint) accepts besides its own.
const std::vector<KeyDoc>& commonTaskKeys();
const std::vector<KeyDoc>& commonConstraintKeys();

/// Builds the task `name` of type spec.type (checks the type's keys; not the common ones' values).
tasks::Task::Ptr buildTask(const std::string& name, const Reader& spec, const BuildContext& context);
constraints::Constraint::Ptr buildConstraint(const std::string& name, const Reader& spec,
                                             const BuildContext& context);

}  // namespace mot::io::detail

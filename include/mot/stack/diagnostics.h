#pragma once
// Why an iHQP solve came out as it did, per level and by name:
//   - the level's status (Optimal, the failure, or not solved because a level above failed), its cost
//     ½‖A x − b‖²_W + cᵀx at x, and whether the task is attained (‖A x − b‖ ≤ 1e-6·max(1, ‖b‖));
//   - the rows that block it: every row and bound of the level's QP with a nonzero multiplier, named
//     ("JointLimits[LKneeSag].upper", "friction_cones[l_sole].fx+"), with the multiplier in the QP's
//     convention (H y + g + Cᵀλ = 0: λ > 0 pushes from an upper side, λ < 0 from a lower one);
//   - for the level that is Infeasible, a small set of rows that conflict: an elastic phase-one
//     (min Σ s + ½ρ‖x − x̄‖² + ½ρ‖s‖², ρ = 1e-6, over l − s ≤ C x ≤ u + s, s ≥ 0, with every row of that
//     level, the bounds, and the levels above held at their optima as equalities "level j (label)[row]")
//     whose rows with a nonzero multiplier are the conflict: the support of a certificate that they cannot
//     hold together. It names each row once.
// Names: Constraint::rowName for general rows; a bound is "<constraint>[<variable>]" with the variable's
// name (variable_names; its index when empty). A side ".lower"/".upper" is added where a row has two finite
// sides and to every bound.
//
// Cost: diagnostics allocate, and an Infeasible level costs one more QP (n + rows variables); nothing
// here runs unless called, so a solve without diagnostics is unchanged (and allocation-free).
#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "mot/solvers/hierarchical_solver.h"
#include "mot/stack/auto_stack.h"

namespace mot::stack {

/// Whether level L's task is attained at x: ‖A x − b‖ ≤ 1e-6·max(1, ‖b‖), the one definition diagnose() and
/// LevelWatch use. `residual` (at least L.rows() long) is the workspace: no allocation.
inline bool levelAttained(const solvers::Level& L, const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> residual) {
  auto r = residual.head(L.rows());
  r.noalias() = L.A * x;
  r -= L.b;
  return r.norm() <= 1e-6 * std::max(1.0, L.b.norm());
}

struct NamedRow {
  std::string name;
  double multiplier = 0;
  bool equality = false;  ///< lower = upper: a row that always holds (its multiplier is its force, not a limit hit)
};

struct LevelDiagnosis {
  int level = 0;
  std::string label;  ///< the level's tasks (the caller's labels, or the task names)
  solvers::Status status = solvers::Status::Optimal;
  bool solved = false;    ///< false from a failed level on
  double cost = 0;        ///< at x (NaN when x has no value)
  bool attained = false;
  std::vector<NamedRow> active;
  std::vector<std::string> conflict;  ///< the failed level only
};

/// After `solver.solve(stack.problem(), x)` returned `status`. `labels` (one per level) and
/// `variable_names` (one per variable) are optional.
std::vector<LevelDiagnosis> diagnose(const AutoStack& stack, const solvers::HierarchicalSolver& solver, solvers::Status status,
                                     const Eigen::VectorXd& x, const std::vector<std::string>& labels = {},
                                     const std::vector<std::string>& variable_names = {});

/// The names of the rows of Ihqp::levelMultipliers(level), then of the n global bounds, per side: row r's
/// name where its multiplier is < 0 (lower[r]) and where it is > 0 (upper[r]), as diagnose() names them.
struct RowNames {
  std::vector<std::string> lower, upper;
  std::vector<char> equality;  ///< per row: lower = upper at the last update
};
RowNames levelRowNames(const AutoStack& stack, int level, const std::vector<std::string>& variable_names = {});

/// One line per level: "level 2 (CoM): Optimal, unattained, cost 0.012; saturated: JointLimits[LKneeSag].upper
/// (3.2), ...; equalities: constraint(dynamics)[base_z] (-310), ..." and for a failed one "conflict: ...".
/// Equality rows are listed apart: they push at every cycle, so calling them saturated would bury the
/// inequalities that did reach a limit.
std::string describe(const std::vector<LevelDiagnosis>& levels);

}  // namespace mot::stack

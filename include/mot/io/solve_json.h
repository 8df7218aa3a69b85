#pragma once
// The JSON report of one solve (mot solve prints it; Python's mot.io.solveReport returns it as a dict):
//
//   {"file", "model", "problem": "velocity"|"inverse_dynamics"|"force", "solver", "stack", "status", "n",
//    "solve_time_us", "solution": [...],
//    "levels": [{"level", "tasks", "rows", "cost", "residual", and with diagnostics "status", "attained",
//                "active": [{"row", "multiplier", "equality"}], "conflict": [row names]}],
//    "constraint_violation", "dropped_collision_pairs": [{"constraint", "links", "distance"}],
//    force and inverse-dynamics problems: "wrenches": {"<link>": [fx, fy, fz, tx, ty, tz] or null, ...},
//    inverse dynamics: "torques": {"<joint>": τ, ...} or null}
//
// Non-finite numbers (a failed first solve's costs) are null: JSON has no NaN.
#include <string>

#include "mot/io/problem_file.h"
#include "mot/io/run.h"

namespace mot::io {

/// The report of `report`, a solveOnce() of `problem`, indented by 2.
std::string solveReportJson(const LoadedProblem& problem, const SolveReport& report);

}  // namespace mot::io

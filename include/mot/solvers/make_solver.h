#pragma once
// Choosing a hierarchical solver by a typed option: SolverOptions holds the options struct of the solver
// wanted, and makeSolver builds that solver for a problem.
//
//   auto solver = mot::solvers::makeSolver(stack.problem(), mot::solvers::IhqpOptions{});
//   solver->solve(stack.problem(), x);
//
// A new solver is one more alternative here and one more case in make_solver.cpp; its callers (io, Python,
// the diagnostics) see only mot/solvers/hierarchical_solver.h.
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "mot/solvers/ehqp.h"
#include "mot/solvers/hierarchical_solver.h"
#include "mot/solvers/ihqp.h"

namespace mot::solvers {

using SolverOptions = std::variant<IhqpOptions, EhqpOptions>;

/// The solver that `options` chooses, built (init) for `problem`.
std::unique_ptr<HierarchicalSolver> makeSolver(const Problem& problem, const SolverOptions& options = IhqpOptions{});
/// "iHQP" or "eHQP": the name of the solver `options` chooses.
const char* solverName(const SolverOptions& options);
/// The names makeSolver knows, in SolverOptions' order ({"iHQP", "eHQP"}).
const std::vector<std::string>& solverNames();
/// The default options of the solver named `name` (as solverNames() spells it); throws std::invalid_argument
/// naming the known solvers (closest first) for another name.
SolverOptions defaultSolverOptions(std::string_view name);

}  // namespace mot::solvers

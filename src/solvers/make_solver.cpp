#include "mot/solvers/make_solver.h"

#include "mot/common/names.h"

namespace mot::solvers {

namespace {
// One builder per alternative of SolverOptions, in its order.
struct Build {
  const Problem& problem;
  std::unique_ptr<HierarchicalSolver> operator()(const IhqpOptions& o) const { return std::make_unique<Ihqp>(problem, o); }
  std::unique_ptr<HierarchicalSolver> operator()(const EhqpOptions& o) const { return std::make_unique<Ehqp>(problem, o); }
};
}  // namespace

std::unique_ptr<HierarchicalSolver> makeSolver(const Problem& problem, const SolverOptions& options) {
  return std::visit(Build{problem}, options);
}

const std::vector<std::string>& solverNames() {
  static const std::vector<std::string> names{"iHQP", "eHQP"};
  static_assert(std::variant_size_v<SolverOptions> == 2, "solverNames: one name per alternative of SolverOptions");
  return names;
}

const char* solverName(const SolverOptions& options) { return solverNames()[options.index()].c_str(); }

SolverOptions defaultSolverOptions(std::string_view name) {
  switch (findNameOrThrow(name, solverNames(), "solver type")) {
    case 0:
      return IhqpOptions{};
    default:
      return EhqpOptions{};
  }
}

}  // namespace mot::solvers

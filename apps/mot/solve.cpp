// mot solve: one solve at the file's initial configuration, printed as JSON (mot/io/solve_json.h).
#include <iostream>

#include "command.h"
#include "mot/io/run.h"
#include "mot/io/solve_json.h"

namespace mot::app {

int solve(const ProblemArgs& a) {
  auto p = io::loadProblem(a.file, a.overrides);
  const auto report = io::solveOnce(p);
  std::cout << io::solveReportJson(p, report) << "\n";
  return report.status == solvers::Status::Optimal ? 0 : 3;
}

}  // namespace mot::app

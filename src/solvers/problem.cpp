#include "mot/solvers/problem.h"

namespace mot::solvers {

const char* toString(Status status) {
  switch (status) {
    case Status::Optimal: return "Optimal";
    case Status::Infeasible: return "Infeasible";
    case Status::IterationLimit: return "IterationLimit";
    case Status::NumericalFailure: return "NumericalFailure";
    case Status::InvalidProblem: return "InvalidProblem";
  }
  return "Unknown";
}

}  // namespace mot::solvers

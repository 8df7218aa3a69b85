#include "mot/qp/status.h"

namespace mot::qp {

const char* toString(Status status) {
  switch (status) {
    case Status::Optimal: return "Optimal";
    case Status::Infeasible: return "Infeasible";
    case Status::IterationLimit: return "IterationLimit";
    case Status::NumericalFailure: return "NumericalFailure";
    case Status::InvalidProblem: return "InvalidProblem";
    case Status::Unbounded: return "Unbounded";
  }
  return "Unknown";
}

}  // namespace mot::qp

// The `mot` Python module: the C++ API with the same names, one submodule per C++ namespace
// (mot.model, mot.force, mot.tasks[.velocity|.force|.acceleration], mot.constraints[.velocity|.force|.acceleration],
// mot.collision, mot.stack, mot.dynamics, mot.solvers, mot.qp, mot.sim, mot.io). C++ std::invalid_argument surfaces as ValueError, std::logic_error as RuntimeError.
#include <pybind11/eval.h>

#include "common.h"

namespace mot::python {

TemporaryProbe& temporaryProbe() {
  static TemporaryProbe probe;
  return probe;
}

namespace {

// Measures the reference counts a temporary operand has inside `__add__` (see TemporaryProbe in common.h).
// If this fails, nothing is ever spliced: `a + b + c` is then nested, which gives the same A, b, W.
void calibrateTemporaries(py::module_& m) {
  auto& probe = temporaryProbe();
  probe.calibrating = true;
  try {
    py::dict scope;
    scope["Constant"] = m.attr("tasks").attr("Constant");
    py::exec(R"(
_a, _b, _c, _d = (Constant(name, [[1.0]], [0.0]) for name in "abcd")
(_a + _b) + (_c + _d)
)",
             scope);
  } catch (const py::error_already_set&) {
    probe.lhs = probe.rhs = -1;
  }
  probe.calibrating = false;
}

}  // namespace

}  // namespace mot::python

PYBIND11_MODULE(mot, m) {
  using namespace mot::python;
  m.doc() = "MoT, Math of Tasks: optimization-based robot control (Python bindings of the C++ library).";
  m.attr("__version__") = "0.1.0";
  bindModel(m);
  bindForce(m);
  bindTasks(m);
  bindConstraints(m);
  bindCollision(m);
  bindStack(m);
  bindDynamics(m);
  bindSolvers(m);
  bindReference(m);
  bindSim(m);
  bindIo(m);
  calibrateTemporaries(m);
}

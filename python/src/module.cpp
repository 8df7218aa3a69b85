// The `mot` Python module: the C++ API with the same names, one submodule per C++ namespace
// (mot.model, mot.force, mot.tasks[.velocity|.force|.acceleration], mot.constraints[.velocity|.force|.acceleration],
// mot.collision, mot.stack, mot.dynamics, mot.solvers, mot.qp, mot.sim, mot.io). C++ std::invalid_argument surfaces as ValueError, std::logic_error as RuntimeError.
#include "common.h"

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
}

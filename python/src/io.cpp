// mot.io: problem files. loadProblem (mot/io/problem_file.h) gives the C++ LoadedProblem; its model, contacts
// and stack keep the whole problem alive (shared_ptrs that alias the problem's ownership), and its tasks and
// constraints hold their own model and contacts, as every task does. And the registered task
// and constraint types (mot/io/schema.h): the list the loader dispatches on and docs/problem_file_types.md
// prints.
#include <optional>

#include "common.h"
#include "mot/io/problem_file.h"
#include "mot/io/run.h"
#include "mot/io/schema.h"
#include "mot/io/solve_json.h"
#include "mot/stack/auto_stack.h"

namespace mot::python {

namespace {

py::list keyList(const std::vector<io::KeyDoc>& keys) {
  py::list out;
  for (const auto& k : keys) out.append(py::make_tuple(k.name, k.doc));
  return out;
}

}  // namespace

using ProblemPtr = std::shared_ptr<io::LoadedProblem>;

// A pointer into the problem that keeps the problem alive.
template <class T>
std::shared_ptr<T> into(const ProblemPtr& p, T* object) {
  return std::shared_ptr<T>(p, object);
}

void bindIo(py::module_& m) {
  auto io = m.def_submodule("io", "Problem files: loadProblem, and the registered task and constraint types.");
  py::class_<io::LoadedProblem, ProblemPtr>(
      io, "LoadedProblem",
      "A problem file built: model, contacts, tasks, constraints, stack, solver and run settings "
      "(mot/io/problem_file.h). Everything it hands out keeps it alive.")
      // The model and contacts are shared, as the tasks built on them share them (mot/common/shared_ref.h).
      .def("model", &io::LoadedProblem::modelPtr)
      .def("contacts",
           [](const ProblemPtr& p) -> ContactsPtr { return std::const_pointer_cast<force::Contacts>(p->contacts()); },
           "None for a velocity problem.")
      .def("layout", &io::LoadedProblem::layout, py::return_value_policy::reference_internal)
      .def("autoStack", [](const ProblemPtr& p) { return into(p, &p->autoStack()); })
      .def("variablesName", &io::LoadedProblem::variablesName)
      .def("isForceProblem", &io::LoadedProblem::isForceProblem)
      .def("isInverseDynamics", &io::LoadedProblem::isInverseDynamics)
      .def("initialConfiguration", &io::LoadedProblem::initialConfiguration, py::return_value_policy::copy)
      // A task or constraint holds its own model and contacts (mot/common/shared_ref.h): handed out as is.
      .def("task", &io::LoadedProblem::task, py::arg("name"),
           "The task by its name in the file (not its `indices` selection).")
      .def("constraint", &io::LoadedProblem::constraint, py::arg("name"))
      .def("taskNames", &io::LoadedProblem::taskNames, py::return_value_policy::copy)
      .def("constraintNames", &io::LoadedProblem::constraintNames, py::return_value_policy::copy)
      .def("stackExpression", &io::LoadedProblem::stackExpression, py::return_value_policy::copy)
      .def("levelLabels", &io::LoadedProblem::levelLabels, py::return_value_policy::copy)
      .def("solverName", &io::LoadedProblem::solverName)
      .def("variableNames", &io::LoadedProblem::variableNames)
      .def("run",
           [](const io::LoadedProblem& p) {
             py::dict d;
             d["dt"] = p.run().dt;
             d["duration"] = p.run().duration;
             d["cycles"] = p.run().cycles();
             return d;
           },
           "The run section: dt (s), duration (s), cycles.")
      .def("setTime", &io::LoadedProblem::setTime, py::arg("t"), "The trajectories' references at time t (s).")
      .def("update", &io::LoadedProblem::update, "model.update(), then every task and constraint.")
      .def(
          "step",
          [](io::LoadedProblem& p) {
            Eigen::VectorXd x = p.solver().solution();
            const auto cycle = p.step(x);
            return py::make_tuple(cycle.status, x, cycle.fallback);
          },
          "One control cycle on the model's state: model.update(), the stack's update, the solve, afterSolve. "
          "Returns (status, x to apply, fallback).")
      .def(
          "afterSolve",
          [](io::LoadedProblem& p, solvers::Status status, Eigen::VectorXd x) {
            const bool fallback = p.autoStack().afterSolve(status, x);
            return py::make_tuple(x, fallback);
          },
          py::arg("status"), py::arg("x"), "autoStack's afterSolve: for a loop that calls update() and solve().")
      .def(
          "solve",
          [](io::LoadedProblem& p) {
            Eigen::VectorXd x;
            const auto status = p.solve(x);
            return py::make_tuple(status, x);
          },
          "One solve of the file's solver on the current problem (after update()): (status, x). A loop calls "
          "afterSolve(status, x) too, or step() for the whole cycle.")
      .def("resetSolver", &io::LoadedProblem::resetSolver)
      .def(
          "solveReport",
          [](io::LoadedProblem& p) {
            const auto report = io::solveOnce(p);
            return py::module_::import("json").attr("loads")(io::solveReportJson(p, report));
          },
          "One solve at t = 0, reported as `mot solve` prints it (mot/io/solve_json.h), as a dict.");
  io.def(
      "loadProblem",
      [](const std::string& path, std::optional<std::string> solver, std::optional<std::string> stack) {
        io::LoadOverrides overrides;
        overrides.solver = std::move(solver);
        overrides.stack = std::move(stack);
        return std::make_shared<io::LoadedProblem>(io::loadProblem(path, overrides));
      },
      py::arg("path"), py::arg("solver") = py::none(), py::arg("stack") = py::none(),
      "Loads a YAML problem file (ValueError naming the file, line and key on bad input); solver and stack "
      "override the file's, as mot's --solver and --stack.");
  io.def(
      "problemTypes",
      [] {
        py::list out;
        for (const auto& t : io::problemTypes()) {
          py::dict d;
          d["family"] = t.family;
          d["kind"] = t.kind;
          d["name"] = t.name;
          d["header"] = t.header;
          d["summary"] = t.summary;
          d["keys"] = keyList(t.keys);
          out.append(d);
        }
        return out;
      },
      "Every type a problem file may name: dicts with family (velocity | force | acceleration), kind (task | "
      "constraint), name, header, summary and keys, a list of (name, documentation).");
  io.def("commonKeys", [](const std::string& kind) { return keyList(io::commonKeys(kind)); }, py::arg("kind"),
         "The keys every task ('task') or constraint ('constraint') accepts, as (name, documentation).");
  io.def("schemaMarkdown", &io::schemaMarkdown, "The types' reference as Markdown (docs/problem_file_types.md).");
}

}  // namespace mot::python

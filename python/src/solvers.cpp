// mot.solvers (Problem, Status, the HierarchicalSolver interface, eHQP, iHQP, their options and makeSolver) and mot.qp (the QP engine's Settings).
// solve() returns (status, x): the C++ out-parameter becomes a fresh numpy array. A solver accepts the
// AutoStack itself wherever C++ takes auto_stack.problem().
// The Problem's matrices are read-only views into the AutoStack that owns them (refilled by update()).
#include <optional>
#include <variant>

#include "common.h"
#include "mot/qp/settings.h"
#include "mot/solvers/make_solver.h"
#include "mot/solvers/problem.h"
#include "mot/stack/auto_stack.h"

namespace mot::python {
namespace {

using solvers::Problem;
using solvers::Status;
constexpr auto kView = py::return_value_policy::reference_internal;

// The common interface (mot/solvers/hierarchical_solver.h): every solver's solve, reports and multipliers, so
// that Python code, diagnose() and LevelWatch take any of them.
void bindHierarchicalSolver(py::module_& m) {
  using solvers::HierarchicalSolver;
  py::class_<HierarchicalSolver>(m, "HierarchicalSolver",
                                 "What every hierarchical solver offers (Ihqp, Ehqp, and what makeSolver builds).")
      .def("name", &HierarchicalSolver::name)
      .def("init", &HierarchicalSolver::init, py::arg("problem"))
      .def(
          "init", [](HierarchicalSolver& self, const stack::AutoStack& s) { self.init(s.problem()); }, py::arg("stack"))
      .def(
          "solve",
          [](HierarchicalSolver& self, const Problem& p) {
            Eigen::VectorXd x = self.solution();
            const Status status = self.solve(p, x);
            return py::make_tuple(status, x);
          },
          py::arg("problem"),
          "One solve: returns (status, x). On failure x is the last good solution: pass both to "
          "stack.afterSolve(status, x), which returns the x to apply (the safe fallback on a failure); "
          "stack.step(solver) is the whole cycle.")
      .def(
          "solve",
          [](HierarchicalSolver& self, const stack::AutoStack& s) {
            Eigen::VectorXd x = self.solution();
            const Status status = self.solve(s.problem(), x);
            return py::make_tuple(status, x);
          },
          py::arg("stack"),
          "One solve of the stack's problem: (status, x). Apply `x, fallback = stack.afterSolve(status, x)`"
          " before using x: on a failure x is the last good solution, and afterSolve replaces it by the safe fallback."
          " stack.step(solver) is the whole cycle.")
      .def("solution", &HierarchicalSolver::solution, py::return_value_policy::copy)
      .def("freedom", &HierarchicalSolver::freedom)
      .def("failedLevel", &HierarchicalSolver::failedLevel)
      .def("levelSolved", &HierarchicalSolver::levelSolved, py::arg("level"))
      .def("hasMultipliers", &HierarchicalSolver::hasMultipliers)
      .def(
          "levelMultipliers",
          [](const HierarchicalSolver& s, int level) -> py::object {
            if (level < 0 || level >= static_cast<int>(s.freedom().size()))
              throw py::index_error("levelMultipliers: no level " + std::to_string(level));
            Eigen::VectorXd rows(s.levelMultiplierRows(level)), bounds(s.solution().size());
            if (!s.levelMultipliers(level, rows, bounds)) return py::none();
            return py::make_tuple(rows, bounds);
          },
          py::arg("level"),
          "(rows, bounds): the level's multipliers at the last solve on the problem's rows (global rows, then "
          "the local constraints of levels 0…level) and bounds; ≥ 0 at an upper side, ≤ 0 at a lower side. None "
          "when the level was not solved or the solver has none (hasMultipliers(): eHQP has no inequalities).");
}

// Binds the concrete solver S: its constructors and its own options.
template <class S, class Options>
py::class_<S, solvers::HierarchicalSolver> bindSolver(py::module_& m, const char* name, const char* doc) {
  py::class_<S, solvers::HierarchicalSolver> c(m, name, doc);
  c.def(py::init<>())
      .def(py::init<const Problem&, const Options&>(), py::arg("problem"), py::arg("options") = Options{})
      .def(py::init([](const stack::AutoStack& s, const Options& o) { return S(s.problem(), o); }), py::arg("stack"),
           py::arg("options") = Options{})
      .def("options", py::overload_cast<>(&S::options), kView, "The options (mutable, in place).");
  return c;
}

void bindProblem(py::module_& m) {
  py::enum_<Status>(m, "Status")
      .value("Optimal", Status::Optimal)
      .value("Infeasible", Status::Infeasible)
      .value("IterationLimit", Status::IterationLimit)
      .value("NumericalFailure", Status::NumericalFailure)
      .value("InvalidProblem", Status::InvalidProblem)
      .value("Unbounded", Status::Unbounded);
  m.def("toString", &solvers::toString, py::arg("status"));

  using solvers::LinearConstraints;
  py::class_<LinearConstraints>(m, "LinearConstraints", "lower ≤ C x ≤ upper.")
      .def_property_readonly("C", [](const LinearConstraints& l) -> const Eigen::MatrixXd& { return l.C; }, kView)
      .def_property_readonly("lower", [](const LinearConstraints& l) -> const Eigen::VectorXd& { return l.lower; }, kView)
      .def_property_readonly("upper", [](const LinearConstraints& l) -> const Eigen::VectorXd& { return l.upper; }, kView)
      .def("rows", &LinearConstraints::rows);
  using solvers::Level;
  py::class_<Level>(m, "Level", "One level of the Problem: min ½‖A x − b‖²_W + cᵀx s.t. its local constraints.")
      .def_property_readonly("A", [](const Level& l) -> const Eigen::MatrixXd& { return l.A; }, kView)
      .def_property_readonly("b", [](const Level& l) -> const Eigen::VectorXd& { return l.b; }, kView)
      .def_property_readonly("W", [](const Level& l) -> const Eigen::MatrixXd& { return l.W; }, kView)
      .def_property_readonly("c", [](const Level& l) -> const Eigen::VectorXd& { return l.c; }, kView)
      .def_property_readonly(
          "constraints", [](const Level& l) -> const LinearConstraints& { return l.constraints; }, kView)
      .def("rows", &Level::rows);
  py::class_<Problem>(m, "Problem", "What a stack hands to a hierarchical solver (mot/solvers/problem.h).")
      .def_readonly("n", &Problem::n)
      .def_property_readonly("levels",
                             [](py::object self) {  // views, kept valid by a reference to the Problem
                               auto& p = self.cast<const Problem&>();
                               py::list out;
                               for (const auto& l : p.levels) out.append(py::cast(&l, kView, self));
                               return out;
                             })
      .def_property_readonly(
          "global_constraints", [](const Problem& p) -> const LinearConstraints& { return p.global; }, kView,
          "The global constraints (C++ Problem::global; `global` is a Python keyword).")
      .def_property_readonly(
          "lower_bound", [](const Problem& p) -> const Eigen::VectorXd& { return p.lower_bound; }, kView)
      .def_property_readonly(
          "upper_bound", [](const Problem& p) -> const Eigen::VectorXd& { return p.upper_bound; }, kView);
}

}  // namespace

void bindSolvers(py::module_& root) {
  py::module_ qp = root.def_submodule("qp", "The dense QP engine's settings (mot::qp).");
  py::class_<qp::Settings>(qp, "Settings")
      .def(py::init<>())
      .def_readwrite("regularization", &qp::Settings::regularization)
      .def_readwrite("max_iterations", &qp::Settings::max_iterations)
      .def_readwrite("warm_start", &qp::Settings::warm_start)
      .def_readwrite("feasibility_tolerance", &qp::Settings::feasibility_tolerance)
      .def_readwrite("dependency_tolerance", &qp::Settings::dependency_tolerance)
      .def_readwrite("optimality_tolerance", &qp::Settings::optimality_tolerance)
      .def_readwrite("absolute_tolerances", &qp::Settings::absolute_tolerances)
      .def_readwrite("max_proximal_passes", &qp::Settings::max_proximal_passes);

  py::module_ m = root.def_submodule("solvers", "Hierarchical solvers eHQP and iHQP (mot::solvers).");
  bindProblem(m);
  bindHierarchicalSolver(m);

  using solvers::EhqpOptions;
  py::class_<EhqpOptions>(m, "EhqpOptions")
      .def(py::init([](double rank_tolerance, double damping) { return EhqpOptions{rank_tolerance, damping}; }),
           py::arg("rank_tolerance") = EhqpOptions{}.rank_tolerance, py::arg("damping") = EhqpOptions{}.damping)
      .def_readwrite("rank_tolerance", &EhqpOptions::rank_tolerance)
      .def_readwrite("damping", &EhqpOptions::damping);
  bindSolver<solvers::Ehqp, EhqpOptions>(m, "Ehqp",
                                          "eHQP: equalities only (inequalities, bounds and c ignored), by the "
                                          "null-space recursion.");

  using solvers::IhqpOptions;
  py::class_<IhqpOptions>(m, "IhqpOptions")
      .def(py::init([](double regularization, double rank_tolerance, std::optional<qp::Settings> qp_settings) {
             IhqpOptions o;
             o.regularization = regularization;
             o.rank_tolerance = rank_tolerance;
             if (qp_settings) o.qp = *qp_settings;
             return o;
           }),
           py::arg("regularization") = IhqpOptions{}.regularization,
           py::arg("rank_tolerance") = IhqpOptions{}.rank_tolerance, py::arg("qp") = py::none())
      .def_readwrite("regularization", &IhqpOptions::regularization)
      .def_readwrite("rank_tolerance", &IhqpOptions::rank_tolerance)
      .def_readwrite("least_norm", &IhqpOptions::least_norm)
      .def_readwrite("qp", &IhqpOptions::qp);
  bindSolver<solvers::Ihqp, IhqpOptions>(m, "Ihqp", "iHQP: a cascade of QPs with inequality constraints.")
      .def("iterations", &solvers::Ihqp::iterations);

  // The typed choice (mot/solvers/make_solver.h): the options' type picks the solver.
  m.def(
      "makeSolver",
      [](const Problem& p, const solvers::SolverOptions& o) { return solvers::makeSolver(p, o); },
      py::arg("problem"), py::arg("options") = IhqpOptions{},
      "The solver the options choose (IhqpOptions → Ihqp, EhqpOptions → Ehqp), built for the problem.");
  m.def(
      "makeSolver",
      [](const stack::AutoStack& s, const solvers::SolverOptions& o) {
        return solvers::makeSolver(s.problem(), o);
      },
      py::arg("stack"), py::arg("options") = IhqpOptions{}, "makeSolver on the stack's problem.");
  m.def("solverNames", &solvers::solverNames, "The solvers makeSolver knows, by the names problem files use.");
}

}  // namespace mot::python

// mot.stack: Level, Stack, AutoStack, and the hard-priority operators of mot/stack/stack.h, added to the
// Task, Level and Stack classes:   a / b  (hard priority),   x << c  (local on a task or Level, global on a Stack;
// a task on the right becomes an equality constraint). Python's precedence of / and << is C++'s, so
//     stack = ((lfoot + rfoot) / com / (lwrist + rwrist) / posture) << joint_limits << velocity_limits
// builds exactly the C++ hierarchy. Level and Stack are values (copied, like in C++); their tasks and
// constraints are shared.
#include <unordered_map>

#include "common.h"
#include "mot/solvers/hierarchical_solver.h"
#include "mot/stack/auto_stack.h"
#include "mot/stack/diagnostics.h"
#include "mot/stack/level_watch.h"

namespace mot::python {
namespace {

using constraints::Constraint;
using stack::AutoStack;
using stack::Level;
using stack::Stack;
using tasks::Task;

// The stack's tasks and constraints by address, to hand AutoStack's update order back as Python objects.
struct Owners {
  std::unordered_map<const void*, Task::Ptr> tasks;
  std::unordered_map<const void*, Constraint::Ptr> constraints;
  void visit(const Task::Ptr& t) {
    if (!tasks.emplace(t.get(), t).second) return;
    for (const auto& c : t->children()) visit(c);
  }
  void visit(const Constraint::Ptr& c) {
    if (!constraints.emplace(c.get(), c).second) return;
    for (const auto& t : c->childTasks()) visit(t);
    for (const auto& k : c->childConstraints()) visit(k);
  }
  explicit Owners(const Stack& s) {
    for (const auto& level : s.levels()) {
      visit(level.task);
      for (const auto& c : level.constraints) visit(c);
    }
    for (const auto& c : s.globalConstraints()) visit(c);
  }
};

void bindLevelAndStack(py::module_& m) {
  py::class_<Level> level(m, "Level", "One priority level: a task and the constraints local to it.");
  level
      .def(py::init([](const Task::Ptr& task, std::vector<Constraint::Ptr> constraints) {
             checkNotNull(task.get(), "Level: task");
             Level l{task, {}};
             for (const auto& c : constraints) l.add(c);
             return l;
           }),
           py::arg("task"), py::arg("constraints") = std::vector<Constraint::Ptr>{})
      .def_readonly("task", &Level::task)
      .def_readonly("constraints", &Level::constraints)
      .def("add", &Level::add, py::arg("constraint"), py::return_value_policy::reference_internal,
           "Adds a local constraint (in place).");

  py::class_<Stack> stack(m, "Stack", "Levels (highest priority first) and global constraints.");
  stack.def(py::init<>())
      .def(py::init<const Task::Ptr&>(), py::arg("task"))
      .def(py::init<Level>(), py::arg("level"))
      .def("levels", &Stack::levels)
      .def("globalConstraints", &Stack::globalConstraints)
      .def("addLevel", &Stack::addLevel, py::arg("level"), py::return_value_policy::reference_internal)
      .def("append", &Stack::append, py::arg("other"), py::return_value_policy::reference_internal)
      .def("addGlobal", &Stack::addGlobal, py::arg("constraint"), py::return_value_policy::reference_internal)
      .def("__len__", [](const Stack& s) { return s.levels().size(); })
      .def("__repr__", [](const Stack& s) {
        std::string r = "<mot.stack.Stack";
        for (const auto& l : s.levels()) r += " / " + l.task->name();
        for (const auto& c : s.globalConstraints()) r += " << " + c->name();
        return r + ">";
      });
  py::implicitly_convertible<Task, Stack>();
  py::implicitly_convertible<Level, Stack>();

  // `/` and `<<` are C++'s own operators (mot/stack/stack.h), for each pair of operand types Python can
  // hold: `/` puts every level of the left above every level of the right; `<<` is local on a task or a
  // Level (gives a Level) and global on a Stack (gives a Stack), and takes a task as a constraint.
  auto task_class = py::reinterpret_borrow<py::class_<Task, Task::Ptr>>(py::type::of<Task>());
  task_class.def("__truediv__", [](const Task::Ptr& a, const Stack& b) { return a / b; }, py::is_operator());
  level.def("__truediv__", [](const Level& a, const Stack& b) { return a / b; }, py::is_operator());
  stack.def("__truediv__", [](const Stack& a, const Stack& b) { return a / b; }, py::is_operator());
  task_class.def("__lshift__", [](const Task::Ptr& t, const Constraint::Ptr& c) { return t << c; }, py::is_operator())
      .def("__lshift__", [](const Task::Ptr& t, const Task::Ptr& c) { return t << c; }, py::is_operator());
  level.def("__lshift__", [](const Level& l, const Constraint::Ptr& c) { return l << c; }, py::is_operator())
      .def("__lshift__", [](const Level& l, const Task::Ptr& c) { return l << c; }, py::is_operator());
  stack.def("__lshift__", [](const Stack& s, const Constraint::Ptr& c) { return s << c; }, py::is_operator())
      .def("__lshift__", [](const Stack& s, const Task::Ptr& c) { return s << c; }, py::is_operator());
}

void bindAutoStack(py::module_& m) {
  py::class_<AutoStack, AutoStack::Ptr>(m, "AutoStack",
                                        "A Stack as the solvers' Problem; update() refills it every cycle.")
      .def(py::init<Stack>(), py::arg("stack"), "From a Stack, a Level or a task.")
      .def(
          "step",
          [](AutoStack& s, solvers::HierarchicalSolver& solver) {
            Eigen::VectorXd x = solver.solution();
            const auto cycle = s.step(solver, x);
            return py::make_tuple(cycle.status, x, cycle.fallback);
          },
          py::arg("solver"),
          "One control cycle on the model's current state (update the model first): update(), the solve, "
          "afterSolve. Returns (status, x to apply, fallback).")
      .def("update", &AutoStack::update,
           "Updates every task and constraint once, then refills problem(). Pure: step() is the cycle.")
      .def(
          "afterSolve",
          [](AutoStack& s, solvers::Status status, Eigen::VectorXd x) {
            const bool fallback = s.afterSolve(status, x);
            return py::make_tuple(x, fallback);
          },
          py::arg("status"), py::arg("x"),
          "Once per cycle after the solve: returns (x to apply, fallback). On a failed solve x is the safe "
          "fallback (brake toward zero within the bounds); then every task and constraint with memory gets x.")
      .def(
          "safeFallback",
          [](const AutoStack& s) {
            Eigen::VectorXd x(s.n());
            s.safeFallback(x);
            return x;
          },
          "The safe fallback of this cycle's bounds (see afterSolve).")
      .def("problem", &AutoStack::problem, py::return_value_policy::reference_internal,
           "The solvers' Problem (read-only views, refilled in place by update()).")
      .def("stack", &AutoStack::stack, py::return_value_policy::copy)
      .def("n", &AutoStack::n)
      .def("levels", &AutoStack::levels)
      .def("tasksInUpdateOrder",
           [](const AutoStack& s) {
             Owners owners(s.stack());
             std::vector<Task::Ptr> out;
             for (const auto* t : s.tasksInUpdateOrder()) out.push_back(owners.tasks.at(t));
             return out;
           })
      .def("constraintsInUpdateOrder",
           [](const AutoStack& s) {
             Owners owners(s.stack());
             std::vector<Constraint::Ptr> out;
             for (const auto* c : s.constraintsInUpdateOrder()) out.push_back(owners.constraints.at(c));
             return out;
           })
      .def(
          "computeCost",
          [](const AutoStack& s, int level, const Eigen::Ref<const Eigen::VectorXd>& x) {
            if (level < 0 || level >= s.levels()) throw py::index_error("AutoStack.computeCost: level out of range");
            if (x.size() != s.n())
              throw std::invalid_argument("AutoStack.computeCost: x has size " + std::to_string(x.size()) +
                                          ", expected " + std::to_string(s.n()));
            return s.computeCost(level, x);
          },
          py::arg("level"), py::arg("x"))
      .def(
          "constraintViolation",
          [](const AutoStack& s, const Eigen::Ref<const Eigen::VectorXd>& x) {
            if (x.size() != s.n())
              throw std::invalid_argument("AutoStack.constraintViolation: x has size " + std::to_string(x.size()) +
                                          ", expected " + std::to_string(s.n()));
            return s.constraintViolation(x);
          },
          py::arg("x"));
}

}  // namespace

// diagnose() as a list of dicts, one per level (mot/stack/diagnostics.h).
void bindDiagnostics(py::module_& m) {
  m.def(
      "diagnose",
      [](const AutoStack& stack, const solvers::HierarchicalSolver& solver, solvers::Status status, const Eigen::VectorXd& x,
         const std::vector<std::string>& labels, const std::vector<std::string>& variable_names) {
        py::list out;
        for (const auto& d : stack::diagnose(stack, solver, status, x, labels, variable_names)) {
          py::list active;
          for (const auto& row : d.active) active.append(py::make_tuple(row.name, row.multiplier));
          py::dict level;
          level["level"] = d.level;
          level["label"] = d.label;
          level["status"] = d.status;
          level["solved"] = d.solved;
          level["cost"] = d.cost;
          level["attained"] = d.attained;
          level["active"] = active;
          level["conflict"] = d.conflict;
          out.append(level);
        }
        return out;
      },
      py::arg("stack"), py::arg("solver"), py::arg("status"), py::arg("x"), py::arg("labels") = std::vector<std::string>{},
      py::arg("variable_names") = std::vector<std::string>{},
      "Per level after a solve: status, cost, attained, the blocking rows (solvers with multipliers: iHQP) by name [(name, multiplier)] and, "
      "for an Infeasible level, the conflicting rows.");
}

// LevelWatch (mot/stack/level_watch.h): a closed loop's per-level attainment and saturated rows.
void bindLevelWatch(py::module_& m) {
  using stack::LevelWatch;
  py::class_<LevelWatch>(m, "LevelWatch",
                         "Per level of a closed loop: the cycles it was unattained and the rows that held it "
                         "(mot run's summary lines). Sized for a stack and its solver (None, or one without multipliers: attainment only).")
      .def(py::init([](const AutoStack& s, const solvers::HierarchicalSolver* solver) { return LevelWatch(s, solver); }),
           py::arg("stack"), py::arg("solver") = nullptr)
      .def("add", [](LevelWatch& w, const AutoStack& s, const solvers::HierarchicalSolver* solver, solvers::Status status, double t,
                     const Eigen::VectorXd& x) { w.add(s, solver, status, t, x); },
           py::arg("stack"), py::arg("solver"), py::arg("status"), py::arg("t"), py::arg("x"),
           "After a cycle at time t whose solve returned `status` applied x.")
      .def("cycles", &LevelWatch::cycles)
      .def(
          "levels",
          [](const LevelWatch& w) {
            py::list out;
            for (const auto& l : w.levels()) {
              py::dict d;
              d["unattained"] = l.unattained;
              d["unsolved"] = l.unsolved;
              d["failed"] = l.failed;
              d["first"] = l.first;
              d["last"] = l.last;
              d["since"] = l.since;
              out.append(d);
            }
            return out;
          },
          "Per level: unattained and unsolved cycles, failed cycles, the first and last unattained t and the start of "
          "the current stretch (−1: none).")
      .def("summary", &LevelWatch::summary, py::arg("stack"), py::arg("labels") = std::vector<std::string>{},
           py::arg("variable_names") = std::vector<std::string>{}, py::arg("rows") = 6,
           "One line per level unattained or failed at some cycle, with its saturated rows by name.");
}

void bindStack(py::module_& root) {
  py::module_ m = root.def_submodule("stack", "The Math of Tasks: Level, Stack, AutoStack (mot::stack).");
  bindLevelAndStack(m);
  bindAutoStack(m);
  bindDiagnostics(m);
  bindLevelWatch(m);
}

}  // namespace mot::python

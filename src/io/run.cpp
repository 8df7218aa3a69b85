#include "mot/io/run.h"

#include "measurements.h"
#include "problem_columns.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "mot/constraints/velocity/collision_damper.h"
#include "mot/tasks/velocity/cartesian.h"
#include "mot/tasks/velocity/com.h"
#include "mot/tasks/velocity/gaze.h"
#include "mot/tasks/velocity/postural.h"

namespace mot::io {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void checkLogSize(const LoadedProblem& p, int cycles, int columns) {
  // The log is kept in memory until the run ends (streaming it to disk is not implemented yet): refuse a run
  // whose log cannot fit, by name, instead of failing in the allocator.
  const double gib = static_cast<double>(cycles) * columns * sizeof(double) / (1024.0 * 1024.0 * 1024.0);
  if (gib > kMaxLogGiB) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "%s: the run's log would take %.1f GiB in memory (%d cycles x %d columns), more than %.0f GiB: "
                  "shorten run.duration or raise run.dt",
                  p.path().c_str(), gib, cycles, columns, kMaxLogGiB);
    throw std::invalid_argument(text);
  }
}

std::vector<std::string> coordinateNames(const model::ModelInterface& model, bool velocity) {
  const int total = velocity ? model.nv() : model.nq();
  std::vector<std::string> names(static_cast<std::size_t>(total));
  for (const auto& joint : model.jointNames()) {
    const int first = velocity ? model.jointIndexV(joint) : model.jointIndexQ(joint);
    int next = total;
    for (const auto& other : model.jointNames()) {
      const int k = velocity ? model.jointIndexV(other) : model.jointIndexQ(other);
      if (k > first && k < next) next = k;
    }
    const std::string prefix = velocity ? "v_" : "q_";
    for (int k = first; k < next; ++k)
      names[static_cast<std::size_t>(k)] =
          next - first == 1 ? prefix + joint : prefix + joint + "_" + std::to_string(k - first);
  }
  return names;
}

Log jointTable(const model::ModelInterface& model, std::vector<std::string>& names) {
  names = coordinateNames(model, false);
  Log table({"q_index", "q_min", "q_max", "v_max"});
  const int offset = model.nq() - model.nv();  // the quaternion's extra coordinate
  for (int i = 0; i < model.nq(); ++i) {
    // v_max is per velocity coordinate: 1-DoF joints after the base map q index i to v index i − offset.
    const int iv = model.isFloatingBase() ? (i < 7 ? -1 : i - offset) : i;
    Eigen::Vector4d row(i, model.qMin()[i], model.qMax()[i], iv >= 0 ? model.vMax()[iv] : kInf);
    table.append(row);
  }
  return table;
}

SolveReport solveOnce(LoadedProblem& p) {
  SolveReport r;
  p.setTime(0.0);
  p.update();
  const auto t0 = std::chrono::steady_clock::now();
  r.status = p.solve(r.x);
  r.solve_us = detail::elapsedUs(t0);
  const auto& problem = p.problem();
  // A failed first solve leaves no solution at all: report the levels without numbers (NaN).
  const bool have_x = r.x.size() == p.autoStack().n();
  for (std::size_t i = 0; i < problem.levels.size(); ++i) {
    if (!have_x) {
      r.levels.push_back({p.levelLabels()[i], problem.levels[i].rows(), std::nan(""), std::nan("")});
      continue;
    }
    LevelReport level;
    level.label = p.levelLabels()[i];
    level.rows = problem.levels[i].rows();
    level.cost = p.autoStack().computeCost(static_cast<int>(i), r.x);
    level.residual = (problem.levels[i].A * r.x - problem.levels[i].b).norm();
    r.levels.push_back(level);
  }
  r.violation = have_x ? p.autoStack().constraintViolation(r.x) : std::nan("");
  r.diagnosis = p.diagnose(r.status, r.x);
  return r;
}

RunResult runClosedLoop(LoadedProblem& p, const std::function<void(int, int)>& progress) {
  if (p.isForceProblem()) throw std::invalid_argument(p.path() + ": runClosedLoop needs a velocity problem");
  auto& model = p.model();
  const int nv = model.nv();

  std::vector<std::string> columns;
  const detail::ProblemColumns problem_columns(p, columns);
  detail::Measurements measurements(p);

  RunResult result;
  result.log = Log(columns);
  result.cycles = p.run().cycles();
  checkLogSize(p, result.cycles, static_cast<int>(columns.size()));
  result.log.reserve(result.cycles);
  Eigen::VectorXd q = p.initialConfiguration(), v = Eigen::VectorXd::Zero(nv), row(columns.size());
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(result.cycles));
  const double dt = p.run().dt;
  const int first_joint_v = model.isFloatingBase() ? 6 : 0;
  result.smoothness = SmoothnessMeter(first_joint_v, nv - first_joint_v);

  for (int k = 0; k < result.cycles; ++k) {
    const double t = k * dt;
    p.setTime(t);
    model.setJointPosition(q);
    model.setJointVelocity(v);  // the robot moves at the velocity applied last cycle (h(q, v), twists)
    if (measurements.any()) {  // the ideal sensors read the robot at this cycle's state
      model.update();
      measurements.readIdeal(t);
    }
    p.update();
    const auto solve = detail::solveAndApply(p, v, result, times);

    problem_columns.fill(row, t, q, v, solve);
    result.log.append(row);
    model.integrate(q, v, dt, q);
    if (progress) progress(k + 1, result.cycles);
  }
  result.q_final = q;
  if (!times.empty()) {
    for (const double us : times) result.total_us += us;
    result.max_us = *std::max_element(times.begin(), times.end());
    result.median_us = detail::median(times);
  }
  return result;
}

Log wrenchTable(const force::Contacts& contacts, const Eigen::VectorXd& x) {
  Log table({"contact", "fx", "fy", "fz", "tx", "ty", "tz", "fx_local", "fy_local", "fz_local", "tx_local", "ty_local",
             "tz_local"});
  for (int i = 0; i < contacts.size(); ++i) {
    Eigen::VectorXd row = Eigen::VectorXd::Zero(13);
    row[0] = i;
    const int w = contacts.wrenchSize();
    row.segment(1, w) = x.segment(contacts.offset(i), w);
    row.segment(7, w) = contacts.localWrench(x, i);
    table.append(row);
  }
  return table;
}

void writeWrenchCsv(const force::Contacts& contacts, const Eigen::VectorXd& x, const std::string& path) {
  const Log table = wrenchTable(contacts, x);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path);
  std::fprintf(f.get(), "contact,link");
  for (int c = 1; c < table.cols(); ++c) std::fprintf(f.get(), ",%s", table.columns()[static_cast<std::size_t>(c)].c_str());
  std::fputc('\n', f.get());
  for (int r = 0; r < table.rows(); ++r) {
    std::fprintf(f.get(), "%d,%s", r, contacts.linkName(r).c_str());
    for (int c = 1; c < table.cols(); ++c) std::fprintf(f.get(), ",%.12g", table.at(r, c));
    std::fputc('\n', f.get());
  }
}

std::string summarize(const LoadedProblem& p, const RunResult& r) {
  std::ostringstream out;
  char line[256];
  const auto& model = p.model();
  std::snprintf(line, sizeof line, "%s: %s, velocity problem, %s, %zu levels, n = %d\n", p.path().c_str(),
                model.name().c_str(), p.solverName(), p.levelLabels().size(), p.autoStack().n());
  out << line;
  std::snprintf(line, sizeof line, "  %d cycles, dt = %g s, t = 0 .. %g s\n", r.cycles, p.run().dt,
                (r.cycles - 1) * p.run().dt);
  out << line;
  out << "  statuses    ";
  bool any = false;
  for (int s = 0; s < 5; ++s)
    if (r.status_counts[static_cast<std::size_t>(s)]) {
      out << (any ? ", " : "") << r.status_counts[static_cast<std::size_t>(s)] << " "
          << solvers::toString(static_cast<solvers::Status>(s));
      any = true;
    }
  out << "\n";
  std::snprintf(line, sizeof line, "  solve time  median %.1f us, max %.1f us, total %.3f s\n", r.median_us, r.max_us,
                r.total_us * 1e-6);
  out << line;
  const int last = r.log.rows() - 1;
  if (last >= 0) {
    out << "  task                       cost (end)      error (end)     error (max)\n";
    for (const auto& name : p.taskNames()) {
      const int cost = r.log.column(name + "_cost");
      double error_end = std::numeric_limits<double>::quiet_NaN(), error_max = error_end;
      if (const int e = r.log.find(name + "_error"); e >= 0) {
        error_end = r.log.at(last, e);
        error_max = 0;
        for (int k = 0; k < r.log.rows(); ++k) error_max = std::max(error_max, r.log.at(k, e));
      }
      std::snprintf(line, sizeof line, "  %-26s %-15.4g %-15.4g %-15.4g\n", name.c_str(), r.log.at(last, cost), error_end,
                    error_max);
      out << line;
    }
    // Closest approach of any joint to a position limit, over the run.
    const auto names = coordinateNames(model, false);
    const int first = model.isFloatingBase() ? 7 : 0;
    double best = kInf, at_t = 0;
    std::string joint, side;
    for (int k = 0; k < r.log.rows(); ++k)
      for (int i = first; i < model.nq(); ++i) {
        const double qi = r.log.at(k, 1 + i);
        if (std::isfinite(model.qMax()[i]) && model.qMax()[i] - qi < best) {
          best = model.qMax()[i] - qi;
          joint = names[static_cast<std::size_t>(i)];
          side = "upper";
          at_t = r.log.at(k, 0);
        }
        if (std::isfinite(model.qMin()[i]) && qi - model.qMin()[i] < best) {
          best = qi - model.qMin()[i];
          joint = names[static_cast<std::size_t>(i)];
          side = "lower";
          at_t = r.log.at(k, 0);
        }
      }
    if (!joint.empty()) {
      std::snprintf(line, sizeof line, "  joint limits closest approach %.4g (%s) to the %s limit at t = %.3f s%s\n",
                    best, joint.c_str(), side.c_str(), at_t, best < -1e-9 ? "  ** VIOLATED **" : "");
      out << line;
    }
    // Collision constraints: the closest approach of their pairs over the run.
    for (const auto& name : p.constraintNames()) {
      const auto* damper = dynamic_cast<const constraints::velocity::CollisionDamper*>(p.constraint(name).get());
      if (!damper) continue;
      const int c = r.log.column(name + "_distance");
      double closest = kInf, t_closest = 0;
      int penetrating = 0;
      for (int k = 0; k < r.log.rows(); ++k) {
        const double d = r.log.at(k, c);
        if (d < closest) {
          closest = d;
          t_closest = r.log.at(k, 0);
        }
        penetrating += d < 0;
      }
      std::snprintf(line, sizeof line, "  %s closest approach %.4f m (d_s %.3f) at t = %.3f s, %d cycles penetrating%s\n",
                    name.c_str(), closest, damper->options().d_s, t_closest, penetrating,
                    closest < damper->options().d_s - 1e-4 ? "  ** BELOW d_s **" : "");
      out << line;
    }
    double worst = 0;
    const int violation = r.log.column("violation");
    for (int k = 0; k < r.log.rows(); ++k) worst = std::max(worst, r.log.at(k, violation));
    std::snprintf(line, sizeof line, "  largest constraint violation by a solution %.3g\n", worst);
    out << line;
    if (r.fallbacks > 0) {
      int first_failure = -1;
      const int fb = r.log.column("fallback");
      for (int k = 0; k < r.log.rows() && first_failure < 0; ++k)
        if (r.log.at(k, fb) != 0) first_failure = k;
      std::snprintf(line, sizeof line, "  failed cycles %d, each given the safe fallback (first at t = %.3f s)\n",
                    r.fallbacks, r.log.at(first_failure, 0));
      out << line;
    }
    out << summarizeSmoothness(r.smoothness, coordinateNames(model, true));
  }
  return out.str();
}

}  // namespace mot::io

#include "mot/io/run.h"

#include "mot/common/math.h"
#include "measurements.h"
#include "problem_columns.h"
#include "run_recorder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "mot/constraints/velocity/collision_damper.h"
#include "mot/constraints/velocity/self_collision.h"

namespace mot::io {

TimeStats::TimeStats(std::int64_t expected) {
  if (expected <= kExactTimes) times_.reserve(static_cast<std::size_t>(std::max<std::int64_t>(expected, 0)));
  else bins_.assign(kBins, 0);
}

namespace {
constexpr double kBinLow = 1e-3, kBinRatio = 1.001;
}  // namespace

void TimeStats::add(double us) {
  ++count_;
  total_ += us;
  max_ = count_ == 1 ? us : std::max(max_, us);
  if (bins_.empty()) {
    if (static_cast<std::int64_t>(times_.size()) < kExactTimes) {
      times_.push_back(us);
      return;
    }
    bins_.assign(kBins, 0);  // more times than announced: from here on, the histogram (one allocation)
    for (const double t : times_) bin(t);
    times_.clear();
    times_.shrink_to_fit();
  }
  bin(us);
}

void TimeStats::bin(double us) {
  const double x = us > kBinLow ? std::log(us / kBinLow) / std::log(kBinRatio) : 0.0;
  ++bins_[static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(kBins - 1)))];
}

double TimeStats::median() {
  if (count_ == 0) return 0.0;
  if (bins_.empty()) return detail::median(times_);
  const std::int64_t rank = count_ / 2;
  std::int64_t seen = 0;
  for (std::size_t b = 0; b < bins_.size(); ++b)
    if ((seen += bins_[b]) > rank) return kBinLow * std::pow(kBinRatio, static_cast<double>(b) + 0.5);
  return max_;
}

RunStatistics::RunStatistics(const LoadedProblem& p, const std::vector<std::string>& columns) {
  auto find = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
  };
  last = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(columns.size()), std::numeric_limits<double>::quiet_NaN());
  for (const auto& name : p.taskNames()) {
    task_cost.push_back(find(name + "_cost"));
    task_error.push_back(find(name + "_error"));
    error_max.push_back(task_error.back() >= 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN());
  }
  const auto& model = p.model();
  first_q_ = model.isFloatingBase() ? 7 : 0;
  nq_ = model.nq();
  q_min_ = model.qMin();
  q_max_ = model.qMax();
  // The summary's collision section is about collision constraints as such (their d_s, their dropped pairs):
  // the type tests here and below ask for exactly that, what no other constraint has.
  for (const auto& name : p.constraintNames())
    if (dynamic_cast<const constraints::velocity::CollisionDamper*>(p.constraint(name).get())) {
      dampers.push_back(name);
      damper_col.push_back(find(name + "_distance"));
      damper_closest.push_back(kInf);
      damper_closest_t.push_back(0.0);
      damper_penetrating.push_back(0);
    }
  violation_ = find("violation");
  fallback_ = find("fallback");
}

void RunStatistics::add(const Eigen::Ref<const Eigen::VectorXd>& row) {
  ++rows;
  last = row;
  for (std::size_t i = 0; i < task_error.size(); ++i)
    if (task_error[i] >= 0) error_max[i] = std::max(error_max[i], row[task_error[i]]);
  for (int i = first_q_; i < nq_; ++i) {  // the closest approach to a position limit: first row, joint, side
    const double qi = row[1 + i];
    if (std::isfinite(q_max_[i]) && q_max_[i] - qi < joint_closest) {
      joint_closest = q_max_[i] - qi;
      joint_closest_q = i;
      joint_closest_upper = true;
      joint_closest_t = row[0];
    }
    if (std::isfinite(q_min_[i]) && qi - q_min_[i] < joint_closest) {
      joint_closest = qi - q_min_[i];
      joint_closest_q = i;
      joint_closest_upper = false;
      joint_closest_t = row[0];
    }
  }
  for (std::size_t k = 0; k < damper_col.size(); ++k) {
    const double d = row[damper_col[k]];
    if (d < damper_closest[k]) {
      damper_closest[k] = d;
      damper_closest_t[k] = row[0];
    }
    damper_penetrating[k] += d < 0;
  }
  if (violation_ >= 0) {
    double& worst = fallback_ >= 0 && row[fallback_] != 0 ? worst_fallback_violation : worst_violation;
    worst = std::max(worst, row[violation_]);
  }
  if (fallback_ >= 0 && std::isnan(first_failure_t) && row[fallback_] != 0) first_failure_t = row[0];
}

std::vector<std::string> coordinateNames(const model::ModelInterface& model, bool velocity) {
  // The model's own names (qNames, vNames: base_x … base_qz for a floating base), prefixed: one spelling of a
  // coordinate everywhere, in the code, the logs and the README.
  const std::string prefix = velocity ? "v_" : "q_";
  std::vector<std::string> names;
  for (const auto& name : velocity ? model.vNames() : model.qNames()) names.push_back(prefix + name);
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
  RunOptions options;
  options.progress = progress;
  return runClosedLoop(p, options);
}

RunResult runClosedLoop(LoadedProblem& p, const RunOptions& options) {
  if (p.isForceProblem())
    throw std::invalid_argument(p.path() + ": runClosedLoop needs a velocity or inverse-dynamics problem (this one's "
                                "x is the contact wrenches: mot solve solves it)");
  auto& model = p.model();
  const int nv = model.nv();
  // Inverse dynamics on the ideal robot: the solution's q̈, held over the period, is what happens: q moves by
  // v dt + ½ q̈ dt² (the step JointLimits and VelocityLimits predict), v by q̈ dt.
  const bool id = p.isInverseDynamics();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(id ? p.autoStack().n() : 0), step = Eigen::VectorXd::Zero(id ? nv : 0);

  std::vector<std::string> columns;
  const detail::ProblemColumns problem_columns(p, columns);
  detail::Measurements measurements(p);

  RunResult result;
  result.cycles = p.run().cycles();
  detail::RunRecorder recorder(p, columns, result.cycles, options, result);
  Eigen::VectorXd q = p.initialConfiguration(), v = Eigen::VectorXd::Zero(nv), row(columns.size());
  TimeStats times(result.cycles);
  const double dt = p.run().dt;
  const int first_joint_v = model.isFloatingBase() ? 6 : 0;
  result.smoothness = SmoothnessMeter(first_joint_v, nv - first_joint_v);

  for (int k = 0; k < result.cycles; ++k) {
    const double t = k * dt;
    p.setTime(t);
    model.setJointPosition(q);
    model.setJointVelocity(v);  // the robot moves at the velocity applied last cycle (h(q, v), twists)
    model.update();  // once per cycle: the sensors and the stack read the same state
    if (measurements.any())  // the ideal sensors read the robot at this cycle's state
      measurements.readIdeal(t);
    const auto solve = detail::stepAndRecord(p, t, id ? x : v, result, times, !id);
    if (id) {
      step = v + 0.5 * dt * x.head(nv);  // the mean velocity over the period
      v += dt * x.head(nv);
      result.smoothness.add(v);
    }

    problem_columns.fill(row, t, q, v, id ? x : v, solve);
    recorder.append(k, row);
    model.integrate(q, id ? step : v, dt, q);
    if (options.progress) options.progress(k + 1, result.cycles);
    if (options.stop && options.stop->load()) {
      result.interrupted = true;
      break;
    }
  }
  recorder.finish();
  result.q_final = q;
  if (times.count() > 0) {
    result.total_us = times.total();
    result.max_us = times.max();
    result.median_us = times.median();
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
  for (int c = 1; c < table.cols(); ++c) std::fprintf(f.get(), ",%s", csvField(table.columns()[static_cast<std::size_t>(c)]).c_str());
  std::fputc('\n', f.get());
  for (int r = 0; r < table.rows(); ++r) {
    std::fprintf(f.get(), "%d,%s", r, csvField(contacts.linkName(r)).c_str());
    for (int c = 1; c < table.cols(); ++c) std::fprintf(f.get(), ",%.12g", table.at(r, c));
    std::fputc('\n', f.get());
  }
}

std::vector<DroppedCollisionPair> droppedCollisionPairs(const LoadedProblem& p) {
  std::vector<DroppedCollisionPair> out;
  for (const auto& name : p.constraintNames())
    if (const auto* self = dynamic_cast<const constraints::velocity::SelfCollision*>(p.constraint(name).get()))
      for (const auto& d : self->droppedPairs()) out.push_back({name, d.links, d.distance});
  return out;
}

// "  SelfCollision dropped 3 of 120 link pairs closer than d_s at the start: A/B 0.012 m, ..." per constraint.
static std::string summarizeDroppedPairs(const LoadedProblem& p) {
  std::ostringstream out;
  out << std::setprecision(3);
  for (const auto& name : p.constraintNames())
    if (const auto* self = dynamic_cast<const constraints::velocity::SelfCollision*>(p.constraint(name).get())) {
      if (self->droppedPairs().empty()) continue;
      out << "  " << name << " dropped " << self->droppedPairs().size() << " of " << self->candidatePairs()
          << " link pairs, closer than d_s at the start (keep them with `keep`):";
      const char* separator = " ";
      for (const auto& d : self->droppedPairs()) {
        out << separator << d.links << " " << d.distance << " m";
        separator = ", ";
      }
      out << "\n";
    }
  return out.str();
}

std::string summarize(const LoadedProblem& p, const RunResult& r) {
  std::ostringstream out;
  char line[256];
  const auto& model = p.model();
  std::snprintf(line, sizeof line, "%s: %s, %s problem, %s, %zu levels, n = %d\n", p.path().c_str(),
                model.name().c_str(), p.isInverseDynamics() ? "inverse-dynamics" : "velocity", p.solverName(),
                p.levelLabels().size(), p.autoStack().n());
  out << line;
  std::snprintf(line, sizeof line, "  %d cycles, dt = %g s, t = 0 .. %g s\n", r.cycles, p.run().dt,
                (r.cycles - 1) * p.run().dt);
  out << line;
  if (r.interrupted) {
    std::snprintf(line, sizeof line, "  ** INTERRUPTED after %lld of %d cycles (t = %g s): what follows is of those **\n",
                  static_cast<long long>(r.rows), r.cycles, (static_cast<double>(r.rows) - 1) * p.run().dt);
    out << line;
  }
  out << "  statuses    ";
  bool any = false;
  for (int s = 0; s < solvers::kStatusCount; ++s)
    if (r.status_counts[static_cast<std::size_t>(s)]) {
      out << (any ? ", " : "") << r.status_counts[static_cast<std::size_t>(s)] << " "
          << solvers::toString(static_cast<solvers::Status>(s));
      any = true;
    }
  out << "\n";
  std::snprintf(line, sizeof line, "  solve time  median %.1f us, max %.1f us, total %.3f s\n", r.median_us, r.max_us,
                r.total_us * 1e-6);
  out << line;
  const RunStatistics& st = r.statistics;
  if (st.rows > 0) {
    out << "  task                       cost (end)      error (end)     error (max)\n";
    for (std::size_t i = 0; i < p.taskNames().size(); ++i) {
      const std::string& name = p.taskNames()[i];
      const int e = st.task_error[i];
      const double error_end = e >= 0 ? st.last[e] : std::numeric_limits<double>::quiet_NaN();
      std::snprintf(line, sizeof line, "  %-26s %-15.4g %-15.4g %-15.4g\n", name.c_str(), st.last[st.task_cost[i]], error_end,
                    st.error_max[i]);
      out << line;
    }
    // Closest approach of any joint to a position limit, over the run.
    if (st.joint_closest_q >= 0) {
      const auto names = coordinateNames(model, false);
      const double best = st.joint_closest;
      std::snprintf(line, sizeof line, "  joint limits closest approach %.4g (%s) to the %s limit at t = %.3f s%s\n",
                    best, names[static_cast<std::size_t>(st.joint_closest_q)].c_str(),
                    st.joint_closest_upper ? "upper" : "lower", st.joint_closest_t, best < -1e-9 ? "  ** VIOLATED **" : "");
      out << line;
    }
    // Collision constraints: the closest approach of their pairs over the run.
    for (std::size_t k = 0; k < st.dampers.size(); ++k) {
      const auto* damper = dynamic_cast<const constraints::velocity::CollisionDamper*>(p.constraint(st.dampers[k]).get());
      const double closest = st.damper_closest[k];
      std::snprintf(line, sizeof line, "  %s closest approach %.4f m (d_s %.3f) at t = %.3f s, %lld cycles penetrating%s\n",
                    st.dampers[k].c_str(), closest, damper->options().d_s, st.damper_closest_t[k],
                    static_cast<long long>(st.damper_penetrating[k]),
                    closest < damper->options().d_s - 1e-4 ? "  ** BELOW d_s **" : "");
      out << line;
    }
    std::snprintf(line, sizeof line, "  largest constraint violation by a solution %.3g\n", st.worst_violation);
    out << line;
    if (r.fallbacks > 0) {
      std::snprintf(line, sizeof line,
                    "  failed cycles %d, each given the safe fallback (first at t = %.3f s; it keeps the bounds, "
                    "not the general rows: largest violation %.3g)\n",
                    r.fallbacks, st.first_failure_t, st.worst_fallback_violation);
      out << line;
    }
    out << summarizeSmoothness(r.smoothness, coordinateNames(model, true));
  }
  out << summarizeDroppedPairs(p);
  // Why: the first failed cycle's conflict, then per level when it was not attained and the rows that held
  // it back (mot/stack/level_watch.h).
  if (!r.first_failure.empty()) out << "  first failure: " << r.first_failure << "\n";
  std::istringstream levels(r.levels.summary(p.autoStack(), p.levelLabels(), p.variableNames()));
  for (std::string level; std::getline(levels, level);) out << "  " << level << "\n";
  return out.str();
}

}  // namespace mot::io

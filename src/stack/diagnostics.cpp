#include "mot/stack/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mot/common/math.h"
#include "mot/qp/solver.h"

namespace mot::stack {
namespace {
// One row of a level's QP, in the original variables: lower ≤ a x ≤ upper, named per side (a global bound's
// two sides may come from different constraints).
struct Row {
  std::string lower_name, upper_name;
  Eigen::VectorXd a;
  double lower, upper;
  bool bound;
};

std::string variable(const std::vector<std::string>& names, int j) {
  return j < static_cast<int>(names.size()) ? names[static_cast<std::size_t>(j)] : std::to_string(j);
}

// The side the multiplier pushes from (> 0: upper), spelled out for bounds and for two-sided rows.
std::string sided(const Row& r, double multiplier) {
  const std::string& name = multiplier > 0 ? r.upper_name : r.lower_name;
  const bool two_sided = r.lower > -kInf && r.upper < kInf && r.lower != r.upper;
  if (!r.bound && !two_sided) return name;
  return name + (multiplier > 0 ? ".upper" : ".lower");
}

// The general rows of level i's QP in the order Ihqp builds them (global rows, then the local blocks of
// levels 0…i: each constraint's general rows, then its bounds as rows), which is levelMultipliers' order.
std::vector<Row> levelRows(const AutoStack& stack, int level, const std::vector<std::string>& names) {
  const int n = stack.n();
  std::vector<Row> rows;
  auto add = [&](const constraints::Constraint& c) {
    for (int r = 0; r < c.rows(); ++r) {
      const std::string name = c.rowName(r);
      rows.push_back({name, name, c.A().row(r).transpose(), c.lowerA()[r], c.upperA()[r], false});
    }
  };
  for (const auto& c : stack.stack().globalConstraints()) add(*c);
  for (int j = 0; j <= level; ++j)
    for (const auto& c : stack.stack().levels()[static_cast<std::size_t>(j)].constraints) {
      add(*c);
      if (!c->hasBounds()) continue;
      for (int v = 0; v < n; ++v) {
        const std::string name = c->name() + "[" + variable(names, v) + "]";
        rows.push_back({name, name, Eigen::VectorXd::Unit(n, v), c->lowerBound()[v], c->upperBound()[v], true});
      }
    }
  return rows;
}

// The global bounds (the intersection of the global constraints' bounds) as rows, each side named after the
// first global constraint whose bound it is.
std::vector<Row> boundRows(const AutoStack& stack, const std::vector<std::string>& names) {
  const auto& p = stack.problem();
  const int n = stack.n();
  std::vector<Row> rows;
  for (Eigen::Index j = 0; j < p.lower_bound.size(); ++j) {
    std::string lower = "bounds", upper = "bounds";
    for (const auto& c : stack.stack().globalConstraints()) {
      if (!c->hasBounds()) continue;
      if (lower == "bounds" && c->lowerBound()[j] == p.lower_bound[j]) lower = c->name();
      if (upper == "bounds" && c->upperBound()[j] == p.upper_bound[j]) upper = c->name();
    }
    const std::string var = "[" + variable(names, static_cast<int>(j)) + "]";
    rows.push_back({lower + var, upper + var, Eigen::VectorXd::Unit(n, j), p.lower_bound[j], p.upper_bound[j], true});
  }
  return rows;
}

// The elastic phase-one (see the header); the rows with a nonzero multiplier, each once.
std::vector<std::string> conflict(const std::vector<Row>& rows, int n, const Eigen::VectorXd& start) {
  const int R = static_cast<int>(rows.size()), N = n + R;
  constexpr double rho = 1e-6;
  const Eigen::MatrixXd H = rho * Eigen::MatrixXd::Identity(N, N);
  Eigen::VectorXd g(N);
  g.head(n) = -rho * start;
  g.tail(R).setOnes();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * R, N);
  Eigen::VectorXd lA = Eigen::VectorXd::Constant(2 * R, -kInf), uA = Eigen::VectorXd::Constant(2 * R, kInf);
  for (int r = 0; r < R; ++r) {
    const Row& row = rows[static_cast<std::size_t>(r)];
    A.row(2 * r).head(n) = row.a.transpose();  // a x − s ≤ upper
    A(2 * r, n + r) = -1.0;
    uA[2 * r] = row.upper;
    A.row(2 * r + 1).head(n) = row.a.transpose();  // a x + s ≥ lower
    A(2 * r + 1, n + r) = 1.0;
    lA[2 * r + 1] = row.lower;
  }
  Eigen::VectorXd l = Eigen::VectorXd::Constant(N, -kInf), u = Eigen::VectorXd::Constant(N, kInf);
  l.tail(R).setZero();
  qp::Solver qp;
  qp.settings().max_iterations = 100 * N;
  std::vector<std::string> out;
  if (qp.solve(H, g, A, lA, uA, l, u) != solvers::Status::Optimal) return out;
  const auto y = qp.rowMultipliers();
  for (int r = 0; r < R; ++r) {
    // Row 2r holds the upper side (y ≥ 0), row 2r + 1 the lower one (y ≤ 0).
    const double m = y[2 * r] != 0.0 ? y[2 * r] : y[2 * r + 1];
    if (std::abs(m) > 1e-6) out.push_back(sided(rows[static_cast<std::size_t>(r)], m));
  }
  return out;
}
}  // namespace

RowNames levelRowNames(const AutoStack& stack, int level, const std::vector<std::string>& variable_names) {
  std::vector<Row> rows = levelRows(stack, level, variable_names);
  for (Row& b : boundRows(stack, variable_names)) rows.push_back(std::move(b));
  RowNames names;
  for (const Row& r : rows) {
    names.lower.push_back(sided(r, -1.0));
    names.upper.push_back(sided(r, 1.0));
    names.equality.push_back(r.lower == r.upper);
  }
  return names;
}

std::vector<LevelDiagnosis> diagnose(const AutoStack& stack, const solvers::HierarchicalSolver& solver, solvers::Status status,
                                     const Eigen::VectorXd& x, const std::vector<std::string>& labels,
                                     const std::vector<std::string>& variable_names) {
  const int n = stack.n(), levels = stack.levels();
  const auto& p = stack.problem();
  const bool have_x = x.size() == n;
  std::vector<LevelDiagnosis> out;
  for (int i = 0; i < levels; ++i) {
    LevelDiagnosis d;
    d.level = i;
    d.label = i < static_cast<int>(labels.size()) ? labels[static_cast<std::size_t>(i)]
                                                   : stack.stack().levels()[static_cast<std::size_t>(i)].task->name();
    d.solved = solver.levelSolved(i);
    d.status = d.solved ? solvers::Status::Optimal : (i == solver.failedLevel() ? status : solvers::Status::Optimal);
    d.cost = have_x ? stack.computeCost(i, x) : std::nan("");
    const auto& L = p.levels[static_cast<std::size_t>(i)];
    Eigen::VectorXd residual(L.rows());
    d.attained = have_x && levelAttained(L, x, residual);
    if (d.solved) {
      // The QP's multipliers: levelMultipliers' rows are levelRows' rows, its bounds the global bounds.
      const std::vector<Row> rows = levelRows(stack, i, variable_names), bounds = boundRows(stack, variable_names);
      Eigen::VectorXd y(solver.levelMultiplierRows(i)), z(n);
      if (solver.levelMultipliers(i, y, z)) {
        for (Eigen::Index r = 0; r < y.size(); ++r)
          if (y[r] != 0.0) {
            const Row& row = rows[static_cast<std::size_t>(r)];
            d.active.push_back({sided(row, y[r]), y[r], row.lower == row.upper});
          }
        for (std::size_t j = 0; j < bounds.size(); ++j) {
          const double zj = z[static_cast<Eigen::Index>(j)];
          if (zj != 0.0) d.active.push_back({sided(bounds[j], zj), zj, bounds[j].lower == bounds[j].upper});
        }
      }
    } else if (i == solver.failedLevel() && status == solvers::Status::Infeasible) {
      std::vector<Row> rows = levelRows(stack, i, variable_names);
      for (Row& b : boundRows(stack, variable_names)) rows.push_back(std::move(b));
      // The levels above at their optima: A_j x = A_j x̄ (x̄ where they left the solve).
      const Eigen::VectorXd& start = solver.levelStart();
      for (int j = 0; j < i; ++j) {
        const auto& Lj = p.levels[static_cast<std::size_t>(j)];
        const std::string label = j < static_cast<int>(labels.size()) ? labels[static_cast<std::size_t>(j)]
                                                                      : stack.stack().levels()[static_cast<std::size_t>(j)].task->name();
        for (int r = 0; r < Lj.rows(); ++r) {
          const double value = Lj.A.row(r).dot(start);
          const std::string name = "level " + std::to_string(j) + " (" + label + ")[" + std::to_string(r) + "]";
          rows.push_back({name, name, Lj.A.row(r).transpose(), value, value, false});
        }
      }
      d.conflict = conflict(rows, n, start);
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::string describe(const std::vector<LevelDiagnosis>& levels) {
  std::string s;
  char number[32];
  for (const auto& d : levels) {
    s += "level " + std::to_string(d.level) + " (" + d.label + "): ";
    if (!d.solved) {
      s += d.status == solvers::Status::Optimal ? "not solved (a level above failed)" : solvers::toString(d.status);
    } else {
      std::snprintf(number, sizeof number, "%.4g", d.cost);
      s += std::string(d.attained ? "attained" : "unattained") + ", cost " + number;
    }
    for (const bool equalities : {false, true}) {
      bool first = true;
      for (const NamedRow& row : d.active) {
        if (row.equality != equalities) continue;
        std::snprintf(number, sizeof number, "%.3g", row.multiplier);
        s += (first ? (equalities ? "; equalities: " : "; saturated: ") : ", ") + row.name + " (" + number + ")";
        first = false;
      }
    }
    if (!d.conflict.empty()) {
      s += "; conflict:";
      for (std::size_t k = 0; k < d.conflict.size(); ++k) s += (k ? ", " : " ") + d.conflict[k];
    }
    s += "\n";
  }
  return s;
}

}  // namespace mot::stack

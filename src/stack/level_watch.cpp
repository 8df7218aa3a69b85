#include "mot/stack/level_watch.h"

#include <algorithm>
#include <cstdio>

#include "mot/stack/diagnostics.h"

namespace mot::stack {

LevelWatch::LevelWatch(const AutoStack& stack, const solvers::HierarchicalSolver* solver)
    : rows_(solver != nullptr && solver->hasMultipliers()) {
  if (!rows_) solver = nullptr;  // a solver without multipliers (eHQP): attainment only
  const auto& p = stack.problem();
  const int n = stack.n();
  int rows = 0, multiplier_rows = 0;
  levels_.resize(p.levels.size());
  occurrences_.resize(p.levels.size());
  global_bound_slot_.assign(p.levels.size(), 0);
  counted_lower_.resize(p.levels.size());
  counted_upper_.resize(p.levels.size());
  for (std::size_t i = 0; i < p.levels.size(); ++i) {
    rows = std::max(rows, p.levels[i].rows());
    const int m = solver ? solver->levelMultiplierRows(static_cast<int>(i)) : 0;
    multiplier_rows = std::max(multiplier_rows, m);
    if (!solver) continue;
    // levelMultipliers' order (mot/solvers/ihqp.h): the global rows, then the local blocks of levels 0…i,
    // each constraint's general rows then its bounds as rows.
    int row = 0, slot = 0;
    auto add = [&](int level, int index, const constraints::Constraint& c) {
      Occurrence o{level, index, row, c.rows(), slot, -1, -1};
      row += c.rows();
      slot += c.rowSubjects();
      if (level >= 0 && c.hasBounds()) {
        o.bound_row = row;
        o.bound_slot = slot;
        row += n;
        slot += n;
      }
      occurrences_[i].push_back(o);
    };
    const auto& globals = stack.stack().globalConstraints();
    for (std::size_t g = 0; g < globals.size(); ++g) add(-1, static_cast<int>(g), *globals[g]);
    for (std::size_t j = 0; j <= i; ++j) {
      const auto& local = stack.stack().levels()[j].constraints;
      for (std::size_t c = 0; c < local.size(); ++c) add(static_cast<int>(j), static_cast<int>(c), *local[c]);
    }
    if (row != m) {  // not the layout this watch knows: attainment only for this level
      occurrences_[i].clear();
      continue;
    }
    global_bound_slot_[i] = slot;
    levels_[i].lower.assign(static_cast<std::size_t>(slot + n), 0);
    levels_[i].upper.assign(static_cast<std::size_t>(slot + n), 0);
    counted_lower_[i].assign(static_cast<std::size_t>(slot + n), -1);
    counted_upper_[i].assign(static_cast<std::size_t>(slot + n), -1);
  }
  residual_.resize(rows);
  y_.resize(multiplier_rows);
  z_.resize(n);
}

const constraints::Constraint& LevelWatch::constraintOf(const AutoStack& stack, const Occurrence& o) {
  if (o.level < 0) return *stack.stack().globalConstraints()[static_cast<std::size_t>(o.index)];
  return *stack.stack().levels()[static_cast<std::size_t>(o.level)].constraints[static_cast<std::size_t>(o.index)];
}

RowNames LevelWatch::slotNames(const AutoStack& stack, int level, const std::vector<std::string>& variable_names) const {
  // The rows' names at the last update (levelRowNames), moved to the slots their rows count into; a subject
  // no row held at the last update is named by its constraint, one-sided.
  const Level& w = levels_[static_cast<std::size_t>(level)];
  const RowNames rows = levelRowNames(stack, level, variable_names);
  RowNames names;
  names.lower.assign(w.lower.size(), "");
  names.upper.assign(w.lower.size(), "");
  names.equality.assign(w.lower.size(), 0);
  auto copy = [&](std::size_t slot, std::size_t row) {
    if (slot >= names.lower.size() || row >= rows.lower.size()) return;
    names.lower[slot] = rows.lower[row];
    names.upper[slot] = rows.upper[row];
    names.equality[slot] = rows.equality[row];
  };
  for (const Occurrence& o : occurrences_[static_cast<std::size_t>(level)]) {
    const constraints::Constraint& c = constraintOf(stack, o);
    for (int r = 0; r < o.rows; ++r) {
      const int s = c.rowSubject(r);
      if (s >= 0) copy(static_cast<std::size_t>(o.slot + s), static_cast<std::size_t>(o.row + r));
    }
    for (int s = 0; s < c.rowSubjects(); ++s) {
      const auto slot = static_cast<std::size_t>(o.slot + s);
      if (names.lower[slot].empty()) names.lower[slot] = names.upper[slot] = c.subjectName(s);
    }
    if (o.bound_row >= 0)
      for (int v = 0; v < stack.n(); ++v)
        copy(static_cast<std::size_t>(o.bound_slot + v), static_cast<std::size_t>(o.bound_row + v));
  }
  // The global bounds follow the rows (none named when the stack has no global bound).
  const int m = static_cast<int>(rows.lower.size() - static_cast<std::size_t>(stack.problem().lower_bound.size()));
  for (int j = 0; j < stack.n(); ++j)
    copy(static_cast<std::size_t>(global_bound_slot_[static_cast<std::size_t>(level)] + j), static_cast<std::size_t>(m + j));
  return names;
}

void LevelWatch::add(const AutoStack& stack, const solvers::HierarchicalSolver* solver, solvers::Status status, double t,
                     const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (solver != nullptr && !solver->hasMultipliers()) solver = nullptr;  // as in the constructor
  const auto& p = stack.problem();
  if (p.levels.size() != levels_.size() || x.size() != stack.n()) return;  // not the stack it was sized for
  ++cycles_;
  last_t_ = t;
  const int failed = status != solvers::Status::Optimal && solver ? solver->failedLevel() : -1;
  if (failed >= 0 && failed < static_cast<int>(levels_.size())) {
    Level& w = levels_[static_cast<std::size_t>(failed)];
    if (w.failed++ == 0) {
      w.first_failure = status;
      w.first_failure_t = t;
    }
  }
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    const auto& L = p.levels[i];
    Level& w = levels_[i];
    if (L.rows() > residual_.size() || L.A.cols() != x.size()) continue;
    if (levelAttained(L, x, residual_)) {
      w.since = -1;
      continue;
    }
    ++w.unattained;
    if (w.first < 0) w.first = t;
    w.last = t;
    if (w.since < 0) w.since = t;
    const int level = static_cast<int>(i);
    if (!rows_ || !solver) continue;
    if (!solver->levelSolved(level)) {
      ++w.unsolved;
      continue;
    }
    const int m = solver->levelMultiplierRows(level);
    if (w.lower.empty() || m > y_.size()) continue;  // not sized for this level's rows (see the constructor)
    auto y = y_.head(m);
    if (!solver->levelMultipliers(level, y, z_)) continue;
    auto count = [&, cycle = cycles_](int slot, double multiplier) {
      const auto k = static_cast<std::size_t>(slot);
      auto& counted = multiplier < 0 ? counted_lower_[i][k] : counted_upper_[i][k];
      if (multiplier == 0.0 || counted == cycle) return;
      counted = cycle;
      ++(multiplier < 0 ? w.lower[k] : w.upper[k]);
    };
    for (const Occurrence& o : occurrences_[i]) {
      const constraints::Constraint& c = constraintOf(stack, o);
      for (int r = 0; r < o.rows; ++r) {
        if (y[o.row + r] == 0.0) continue;
        const int s = c.rowSubject(r);
        if (s >= 0) count(o.slot + s, y[o.row + r]);
      }
      if (o.bound_row >= 0)
        for (int v = 0; v < stack.n(); ++v) count(o.bound_slot + v, y[o.bound_row + v]);
    }
    for (Eigen::Index j = 0; j < z_.size(); ++j) count(global_bound_slot_[i] + static_cast<int>(j), z_[j]);
  }
}

std::string LevelWatch::summary(const AutoStack& stack, const std::vector<std::string>& labels,
                                const std::vector<std::string>& variable_names, int rows) const {
  std::string out;
  char text[160];
  for (std::size_t i = 0; i < levels_.size(); ++i) {
    const Level& w = levels_[i];
    const std::string label = i < labels.size() ? labels[i] : stack.stack().levels()[i].task->name();
    if (w.failed > 0) {
      std::snprintf(text, sizeof text, "level %zu (%s) failed at %lld of %lld cycles, the first (t = %.4g s) %s\n", i,
                    label.c_str(), static_cast<long long>(w.failed), static_cast<long long>(cycles_),
                    w.first_failure_t, solvers::toString(w.first_failure));
      out += text;
    }
    if (w.unattained == 0) continue;
    if (w.since >= 0) {
      std::snprintf(text, sizeof text, "level %zu (%s) unattained from t = %.4g s to the end (%lld of %lld cycles)", i,
                    label.c_str(), w.since, static_cast<long long>(w.unattained), static_cast<long long>(cycles_));
    } else {
      std::snprintf(text, sizeof text, "level %zu (%s) unattained at %lld of %lld cycles, between t = %.4g and %.4g s",
                    i, label.c_str(), static_cast<long long>(w.unattained), static_cast<long long>(cycles_), w.first,
                    w.last);
    }
    out += text;
    // The rows by how often they pushed while the level was unattained, each side on its own.
    std::vector<std::size_t> order;
    for (std::size_t k = 0; k < 2 * w.lower.size(); ++k)
      if ((k < w.lower.size() ? w.lower[k] : w.upper[k - w.lower.size()]) > 0) order.push_back(k);
    auto count = [&](std::size_t k) { return k < w.lower.size() ? w.lower[k] : w.upper[k - w.lower.size()]; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return count(a) > count(b); });
    // Equality rows push at every cycle: listed apart, after the inequalities that reached a limit.
    std::vector<std::size_t> saturated, equalities;
    RowNames names;
    if (!order.empty()) names = slotNames(stack, static_cast<int>(i), variable_names);
    auto nameOf = [&](std::size_t k) -> const std::string& {
      return k < w.lower.size() ? names.lower[k] : names.upper[k - w.lower.size()];
    };
    for (const std::size_t k : order) {
      const std::size_t row = k < w.lower.size() ? k : k - w.lower.size();
      (row < names.equality.size() && names.equality[row] ? equalities : saturated).push_back(k);
    }
    const std::size_t most = static_cast<std::size_t>(std::max(rows, 0));
    if (!saturated.empty()) {
      out += "; saturated:";
      const std::size_t shown = std::min(saturated.size(), most);
      for (std::size_t s = 0; s < shown; ++s) {
        std::snprintf(text, sizeof text, " (%lld cycles)", static_cast<long long>(count(saturated[s])));
        out += (s ? ", " : " ") + nameOf(saturated[s]) + text;
      }
      if (shown < saturated.size()) out += ", and " + std::to_string(saturated.size() - shown) + " more";
    }
    if (!equalities.empty()) {
      out += "; equalities held:";
      const std::size_t shown = std::min(equalities.size(), most);
      for (std::size_t s = 0; s < shown; ++s) out += (s ? ", " : " ") + nameOf(equalities[s]);
      if (shown < equalities.size()) out += ", and " + std::to_string(equalities.size() - shown) + " more";
    }
    if (rows_ && w.unsolved > 0) {
      std::snprintf(text, sizeof text, "%s not solved at %lld of those cycles (a failed cycle)", order.empty() ? ";" : ",",
                    static_cast<long long>(w.unsolved));
      out += text;
    } else if (rows_ && saturated.empty()) {
      out += "; no row saturated (the levels above, or the task's own rank, hold it)";
    }
    out += "\n";
  }
  return out;
}

}  // namespace mot::stack

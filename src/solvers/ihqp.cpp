#include "mot/solvers/ihqp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mot/common/math.h"
#include "null_space_update.h"
#include "sparse_product.h"
#include "weight_root.h"

namespace mot::solvers {
namespace {
bool noNan(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isnan(v[i])) return false;
  return true;
}

// Every entry finite (as Eigen's allFinite, in a fraction of the instructions): x·0 is 0 for finite x
// and NaN for ±∞ and NaN, so the vectorised sum of x·0 is 0 exactly when all entries are finite
// (IEEE arithmetic assumed: under -ffast-math the compiler may fold x·0 to 0).
bool allFinite(const Eigen::MatrixXd& M) { return M.size() == 0 || (M.array() * 0.0).sum() == 0.0; }
bool allFinite(const Eigen::VectorXd& v) { return v.size() == 0 || (v.array() * 0.0).sum() == 0.0; }

bool constraintsValid(const LinearConstraints& c) {
  return allFinite(c.C) && noNan(c.lower) && noNan(c.upper);
}
}  // namespace

Ihqp::Ihqp() = default;
Ihqp::Ihqp(const Problem& problem, const IhqpOptions& options) : options_(options) { init(problem); }
Ihqp::~Ihqp() = default;
Ihqp::Ihqp(Ihqp&&) noexcept = default;
Ihqp& Ihqp::operator=(Ihqp&&) noexcept = default;

void Ihqp::init(const Problem& problem) {
  n_ = problem.n;
  blocks_ = problem.blocks;
  const int levels = static_cast<int>(problem.levels.size());
  level_rows_.resize(levels);
  level_constraint_rows_.resize(levels);
  max_level_rows_ = 0;
  total_constraint_rows_ = global_rows_ = problem.global.rows();
  for (int i = 0; i < levels; ++i) {
    level_rows_[i] = problem.levels[i].rows();
    level_constraint_rows_[i] = problem.levels[i].constraints.rows();
    max_level_rows_ = std::max(max_level_rows_, level_rows_[i]);
    total_constraint_rows_ += level_constraint_rows_[i];
  }
  bounds_ = problem.lower_bound.size() == n_ && n_ > 0;
  const int n = n_, rows_cap = total_constraint_rows_ + n;
  qps_.clear();
  weights_.clear();
  weights_.resize(levels);
  int rows_so_far = global_rows_;
  for (int i = 0; i < levels; ++i) {
    rows_so_far += level_constraint_rows_[i];
    qps_.emplace_back();  // sized once below, with room for the level's M (the least-squares form)
    qps_.back().settings() = options_.qp;
    qps_.back().resize(n, rows_so_far + n, level_rows_[i]);
    weights_[i].reserve(level_rows_[i]);
  }
  qps_.emplace_back();  // the least-norm stage: every row, H = I
  qps_.back().settings() = options_.qp;
  qps_.back().resize(n, rows_so_far + n);
  Z_.setZero(n, n);
  Zs_.setZero(n, n);
  H_.setZero(n, n);
  sparse_ = std::make_unique<detail::SparseProduct>();
  sparse_->reserve(max_level_rows_, n);
  qr_.reserve(std::max(n, 1), std::max(max_level_rows_, 1));
  N_.setZero(n, n);
  AZ_.setZero(max_level_rows_, n);
  M_.setZero(max_level_rows_, n);
  C_.setZero(rows_cap, n);
  for (Eigen::VectorXd* v : {&xbar_, &g_, &lb_, &ub_, &work_}) v->setZero(n);
  e_.setZero(max_level_rows_);
  ew_.setZero(max_level_rows_);
  lo_.setZero(rows_cap);
  hi_.setZero(rows_cap);
  if (solution_.size() != n) solution_.setZero(n);
  freedom_.assign(levels, n);
  solved_.assign(static_cast<std::size_t>(levels), 0);
  identity_.assign(static_cast<std::size_t>(levels), 1);
}

bool Ihqp::shapeMatches(const Problem& p) const {
  if (!levelShapesMatch(p, n_, blocks_, level_rows_, level_constraint_rows_, global_rows_)) return false;
  for (const Level& L : p.levels)
    if (L.c.size() != 0 && L.c.size() != n_) return false;
  const bool bounds = p.lower_bound.size() == n_ && n_ > 0;
  if (bounds != bounds_) return false;
  if (bounds && p.upper_bound.size() != n_) return false;
  if (!bounds && (p.lower_bound.size() != 0 || p.upper_bound.size() != 0)) return false;
  return true;
}

bool Ihqp::dataValid(const Problem& p) const {
  if (!constraintsValid(p.global)) return false;
  for (const Level& L : p.levels)
    if (!allFinite(L.A) || !allFinite(L.b) || !allFinite(L.W) || !allFinite(L.c) ||
        !constraintsValid(L.constraints))
      return false;
  return noNan(p.lower_bound) && noNan(p.upper_bound);
}

// Levels in priority order, each a QP over what the levels above left free (x = x̄ + Z y): its reduced
// task (reduceTask), its cost (formCost), every constraint so far as rows in y (constraintRows), then x̄
// moves by Z y and the level is frozen into Z (freezeLevel).
Status Ihqp::solve(const Problem& problem, Eigen::VectorXd& x) {
  iterations_ = 0;
  failed_level_ = -1;
  std::fill(solved_.begin(), solved_.end(), 0);  // before any return: a rejected problem solved no level
  if (!shapeMatches(problem) || !dataValid(problem)) return Status::InvalidProblem;
  const int n = n_, levels = static_cast<int>(level_rows_.size());
  auto xbar = xbar_.head(n);
  xbar.setZero();
  int k = n;               // free dimension
  bool identity = true;    // Z = I (nothing fixed yet): bounds stay bounds, no products with Z

  // The least-norm stage after the last level (IhqpOptions::least_norm): min ½‖x̄ + Z y‖² over what the
  // levels left free, every constraint kept. It is i == levels in this loop, a level with H = ZᵀZ = I.
  bool last_form_h = false;
  for (int i = 0; i <= levels; ++i) {
    const bool stage = i == levels;
    if (stage && (!options_.least_norm || k == 0 || levels == 0 || last_form_h)) break;
    const Level* L = stage ? nullptr : &problem.levels[static_cast<std::size_t>(i)];
    const int r = stage ? 0 : level_rows_[i];
    qps_[i].settings() = options_.qp;
    if (L && !reduceTask(*L, i, k, identity)) return Status::InvalidProblem;
    // A level with fewer rows than freedom (the usual case) stays in least-squares form: the QP factors Mᵀ
    // by QR, which also gives this level's null space below, instead of forming and factoring H. With at
    // least as many rows as freedom (a posture at the bottom), the k x k H is the smaller object: it is
    // formed, and the QR only made if a level below needs the null space.
    const bool form_h = r >= k || stage;
    formCost(L, i, r, k, identity, form_h);
    const LevelRows rows = constraintRows(problem, i, k, identity);
    const auto M = M_.topLeftCorner(r, k);
    const auto g = g_.head(k);
    const int m = rows.rows;
    const auto rows_block = rows.bounds_only ? Z_.topLeftCorner(n, k) : C_.topLeftCorner(m, k);
    const Eigen::Index nb = rows.bounds;
    const Status status =
        form_h ? qps_[i].solve(H_.topLeftCorner(k, k), g, rows_block, lo_.head(m), hi_.head(m), lb_.head(nb),
                               ub_.head(nb))
               : qps_[i].solveLeastSquares(M, options_.regularization, g, rows_block, lo_.head(m), hi_.head(m),
                                           lb_.head(nb), ub_.head(nb));
    iterations_ += qps_[i].iterations();
    // The stage only breaks ties: if its QP fails, x̄ still holds every level at its optimum.
    if (stage && status != Status::Optimal) break;
    if (status != Status::Optimal) {
      failed_level_ = i;
      return status;
    }
    if (stage) {
      if (identity) xbar += qps_[i].solution();
      else xbar.noalias() += Z_.leftCols(k) * qps_[i].solution();
      break;
    }
    solved_[static_cast<std::size_t>(i)] = 1;
    identity_[static_cast<std::size_t>(i)] = identity ? 1 : 0;
    const auto y = qps_[i].solution();
    if (identity) xbar += y;
    else xbar.noalias() += Z_.leftCols(k) * y;

    // Freeze this level: Z ← Z · null(M), from the QP's QR of Mᵀ (MᵀP = QR, complete; the pivots above
    // the rank tolerance count, and Q's columns after them span null(M)).
    // The last level is frozen too when the least-norm stage follows, unless it has at least as many rows
    // as freedom (a posture): its QR is not otherwise made, and such a level fixes what is left.
    if ((i + 1 < levels || (options_.least_norm && !form_h)) && r > 0 && k > 0) {
      if (form_h) qr_.computeTranspose(M, 0.0);
      const qp::PivotedQr& qr = form_h ? qr_ : qps_[i].leastSquaresQr();
      const int rank = qr.pivotsAbove(options_.rank_tolerance * weights_[i].norm() * L->A.norm());
      if (rank > 0) {
        k = detail::freezeLevel(qr, rank, k, identity, Z_, Zs_, N_, work_);
        identity = false;
      }
    }
    freedom_[i] = k;
    last_form_h = form_h;
  }
  if (x.size() != n) x.resize(n);
  x = xbar;
  solution_ = xbar;
  return Status::Optimal;
}

// Level i's reduced task in M_, e_: M = F A Z, e = F (A x̄ − b), F the weight's root (false: W is not
// positive semi-definite).
bool Ihqp::reduceTask(const Level& L, int i, int k, bool identity) {
  const int r = level_rows_[i];
  auto M = M_.topLeftCorner(r, k);
  auto e = e_.head(r);
  auto& root = weights_[i];
  if (!root.compute(L.W)) return false;
  if (r == 0) return true;
  e.noalias() = L.A * xbar_.head(n_);
  e -= L.b;
  if (root.identity()) {
    if (identity) M = L.A;
    else sparse_->multiply(L.A, Z_.leftCols(k), M);
    return true;
  }
  auto AZ = AZ_.topLeftCorner(r, k);
  if (identity) AZ = L.A;
  else sparse_->multiply(L.A, Z_.leftCols(k), AZ);
  if (root.diagonal()) {  // row scaling, O(r·k) instead of O(r²·k)
    M = root.d().head(r).asDiagonal() * AZ;
    e.array() *= root.d().head(r).array();
  } else {
    M.noalias() = root.F() * AZ;
    auto Fe = ew_.head(r);
    Fe.noalias() = root.F() * e;
    e = Fe;
  }
  return true;
}

// The QP's cost over y: H = MᵀM + λI (formed only when form_h) and g = Mᵀe + λ Zᵀx̄ + Zᵀc; for the
// least-norm stage (L null), H = I and g = Zᵀx̄, both times (1 + λ).
void Ihqp::formCost(const Level* L, int i, int r, int k, bool identity, bool form_h) {
  const int n = n_;
  const double lambda = options_.regularization;
  const bool stage = L == nullptr;
  const auto M = M_.topLeftCorner(r, k);
  const auto e = e_.head(r);
  const auto xbar = xbar_.head(n);
  if (form_h) {
    auto H = H_.topLeftCorner(k, k);
    H.setZero();
    if (stage) H.diagonal().setOnes();  // ZᵀZ, Z orthonormal
    else H.selfadjointView<Eigen::Lower>().rankUpdate(M.transpose());
    H.diagonal().array() += lambda;
    // As in least-squares form, the QP's ε is the least curvature: H already carries λ (and the stage
    // H = I more), so only what ε asks beyond that is added.
    const double least = stage ? 1.0 + lambda : lambda;
    qps_[i].settings().regularization = std::max(0.0, options_.qp.regularization - least);
  }
  auto g = g_.head(k);
  if (r > 0)
    g.noalias() = M.transpose() * e;
  else
    g.setZero();
  if (stage) {  // ½‖x̄ + Zy‖²: g = Zᵀx̄ (λ folded in: (1 + λ)·, the same minimiser)
    if (identity) g = xbar;
    else g.noalias() = Z_.leftCols(k).transpose() * xbar;
    g *= 1.0 + lambda;
  } else if (identity) {
    g += lambda * xbar;
    if (L->c.size() == n) g += L->c;
  } else {
    g.noalias() += lambda * Z_.leftCols(k).transpose() * xbar;
    if (L->c.size() == n) g.noalias() += Z_.leftCols(k).transpose() * L->c;
  }
}

// Constraint rows for level i (the stage: i == levels): global, then the local ones of levels 0…i, each
// as C Z y within sides − C x̄, into C_, lo_, hi_; then the bounds, as bounds while Z = I (lb_, ub_) and as
// rows Z y after.
Ihqp::LevelRows Ihqp::constraintRows(const Problem& problem, int i, int k, bool identity) {
  const int n = n_, levels = static_cast<int>(level_rows_.size());
  const auto xbar = xbar_.head(n);
  LevelRows out;
  int& row = out.rows;
  // Rows the level above already had were met by x̄ only to the QP's feasibility tolerance; y = 0
  // must stay feasible here, or a row whose direction is now frozen turns a 1e-9 slip into
  // infeasibility. So their shifted sides are widened to contain 0 (by at most that tolerance).
  auto addBlock = [&](const LinearConstraints& c, bool seen_above) {
    const int cr = c.rows();
    if (cr == 0) return;
    auto block = C_.block(row, 0, cr, k);
    if (identity) block = c.C;
    else block.noalias() = c.C * Z_.leftCols(k);
    // C x̄ goes into hi_ first, then the sides are formed in place.
    hi_.segment(row, cr).noalias() = c.C * xbar;
    for (int t = 0; t < cr; ++t) {
      const double cx = hi_[row + t];
      lo_[row + t] = c.lower[t] == -kInf ? -kInf : c.lower[t] - cx;
      hi_[row + t] = c.upper[t] == kInf ? kInf : c.upper[t] - cx;
      if (seen_above) {
        lo_[row + t] = std::min(lo_[row + t], 0.0);
        hi_[row + t] = std::max(hi_[row + t], 0.0);
      }
    }
    row += cr;
  };
  addBlock(problem.global, i > 0);
  for (int j = 0; j <= i && j < levels; ++j) addBlock(problem.levels[static_cast<std::size_t>(j)].constraints, j < i);
  if (!bounds_) return out;
  auto shiftBounds = [&](Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) {
    for (int t = 0; t < n; ++t) {
      lo[t] = problem.lower_bound[t] == -kInf ? -kInf : problem.lower_bound[t] - xbar[t];
      hi[t] = problem.upper_bound[t] == kInf ? kInf : problem.upper_bound[t] - xbar[t];
      if (i > 0) {
        lo[t] = std::min(lo[t], 0.0);
        hi[t] = std::max(hi[t], 0.0);
      }
    }
  };
  if (identity) {
    shiftBounds(lb_.head(n), ub_.head(n));
    out.bounds = n;
  } else {
    // Bounds as rows Z y: when they are the only rows, Z itself is the row block (no copy).
    if (row == 0) out.bounds_only = true;
    else C_.block(row, 0, n, k) = Z_.leftCols(k);
    shiftBounds(lo_.segment(row, n), hi_.segment(row, n));
    row += n;
  }
  return out;
}

int Ihqp::levelMultiplierRows(int level) const {
  int rows = global_rows_;
  for (int j = 0; j <= level && j < static_cast<int>(level_constraint_rows_.size()); ++j)
    rows += level_constraint_rows_[static_cast<std::size_t>(j)];
  return rows;
}

bool Ihqp::levelMultipliers(int level, Eigen::Ref<Eigen::VectorXd> rows, Eigen::Ref<Eigen::VectorXd> bounds) const {
  if (level < 0 || level >= static_cast<int>(qps_.size()) || !solved_[static_cast<std::size_t>(level)]) return false;
  const int m = levelMultiplierRows(level);
  if (rows.size() != m || bounds.size() != n_) return false;
  const qp::Solver& qp = qps_[static_cast<std::size_t>(level)];
  // The level's QP rows are C Z y for exactly these rows, in this order (solve()), then, once Z ≠ I, the
  // bounds as rows Z y; with Z = I the bounds are the QP's own bounds.
  const auto y = qp.rowMultipliers();
  rows = y.head(m);
  bounds.setZero();
  if (!bounds_) return true;
  if (identity_[static_cast<std::size_t>(level)]) bounds = qp.boundMultipliers();
  else bounds = y.segment(m, n_);
  return true;
}

}  // namespace mot::solvers

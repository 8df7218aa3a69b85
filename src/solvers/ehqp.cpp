#include "mot/solvers/ehqp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mot/common/warnings.h"
#include "null_space_update.h"
#include "sparse_product.h"
#include "weight_root.h"

namespace mot::solvers {

Ehqp::Ehqp() = default;
Ehqp::Ehqp(const Problem& problem, const EhqpOptions& options) : options_(options) { init(problem); }
Ehqp::~Ehqp() = default;
Ehqp::Ehqp(Ehqp&&) noexcept = default;
Ehqp& Ehqp::operator=(Ehqp&&) noexcept = default;

void Ehqp::init(const Problem& problem) {
  n_ = problem.n;
  blocks_ = problem.blocks;
  const int levels = static_cast<int>(problem.levels.size());
  level_rows_.resize(levels);
  level_constraint_rows_.resize(levels);
  global_rows_ = problem.global.rows();
  equality_cap_ = global_rows_;
  int max_rows = 0;
  for (int i = 0; i < levels; ++i) {
    level_rows_[i] = problem.levels[i].rows();
    level_constraint_rows_[i] = problem.levels[i].constraints.rows();
    equality_cap_ += level_constraint_rows_[i];
    max_rows = std::max(max_rows, level_rows_[i]);
  }
  rows_cap_ = std::max({max_rows, equality_cap_, 1});
  const int n = std::max(n_, 1);
  weights_.clear();
  weights_.resize(levels);
  for (int i = 0; i < levels; ++i) weights_[i].reserve(level_rows_[i]);
  qr_.reserve(n, rows_cap_);
  qr_ls_.reserve(rows_cap_ + n, n);
  Z_.setZero(n, n);
  Zs_.setZero(n, n);
  N_.setZero(n, n);
  sparse_ = std::make_unique<detail::SparseProduct>();
  sparse_->reserve(rows_cap_, n);
  M_.setZero(rows_cap_, n);
  AZ_.setZero(rows_cap_, n);
  S_.setZero(rows_cap_ + n, n);
  xbar_.setZero(n);
  y_.setZero(n);
  work_.setZero(n);
  t_.setZero(rows_cap_);
  tw_.setZero(rows_cap_);
  rhs_.setZero(rows_cap_ + n);
  if (solution_.size() != n_) solution_.setZero(n_);
  freedom_.assign(levels, n_);
  warnIgnored(problem);
}

void Ehqp::warnIgnored(const Problem& problem) {
  // What the recursion leaves out (see the header), said once per process: a run whose every cycle is
  // "Optimal" may still violate these rows, and the summary's Optimal count would not say why.
  auto inequalities = [](const LinearConstraints& c) {
    int count = 0;
    for (Eigen::Index r = 0; r < c.lower.size(); ++r) count += c.lower[r] != c.upper[r] ? 1 : 0;
    return count;
  };
  ignored_rows_ = inequalities(problem.global);
  bool linear = false;
  for (const auto& level : problem.levels) {
    ignored_rows_ += inequalities(level.constraints);
    linear = linear || level.c.size() > 0;
  }
  ignored_bounds_ = 0;
  for (Eigen::Index j = 0; j < problem.lower_bound.size(); ++j)
    ignored_bounds_ += std::isfinite(problem.lower_bound[j]) || std::isfinite(problem.upper_bound[j]) ? 1 : 0;
  if (ignored_rows_ == 0 && ignored_bounds_ == 0 && !linear) return;
  std::string what;
  if (ignored_rows_ > 0) what += std::to_string(ignored_rows_) + " inequality rows";
  if (ignored_bounds_ > 0) what += (what.empty() ? "" : ", ") + std::to_string(ignored_bounds_) + " variable bounds";
  if (linear) what += (what.empty() ? std::string() : ", ") + "the levels' linear terms";
  warn("eHQP ignores this problem's " + what +
       ": its solutions may violate them while every solve is Optimal (iHQP honours them)");
}

bool Ehqp::shapeMatches(const Problem& p) const {
  return levelShapesMatch(p, n_, blocks_, level_rows_, level_constraint_rows_, global_rows_);
}

void Ehqp::step(int r, double scale, bool freeze) {
  const int k = k_;
  if (r == 0 || k == 0) return;
  auto M = M_.topLeftCorner(r, k);
  // The QR of Mᵀ leaves out the variables M does not touch (see PivotedQr::computeTranspose).
  const int rank = qr_.computeTranspose(M, options_.rank_tolerance * scale);
  if (rank == 0) return;
  // Mᵀ P = Q R: with y = Q₁w the residual is ‖R₁ᵀw − Pᵀt‖; R₁ᵀ (r × ρ, full column rank) is solved by a
  // second QR, with μI stacked below it when damped.
  const double mu = options_.damping;
  const int rows = r + (mu > 0.0 ? rank : 0);
  auto S = S_.topLeftCorner(rows, rank);
  S.setZero();
  const auto& perm = qr_.permutation();
  for (int i = 0; i < rank; ++i)
    for (int j = i; j < r; ++j) S(j, i) = qr_.r(i, j);
  auto rhs = rhs_.head(rows);
  for (int j = 0; j < r; ++j) rhs[j] = t_[perm[j]];
  if (mu > 0.0) {
    for (int i = 0; i < rank; ++i) S(r + i, i) = mu;
    rhs.tail(rank).setZero();
  }
  const int rank_ls = qr_ls_.compute(S, 0.0);  // full column rank by construction
  qr_ls_.applyQt(rhs);
  auto w = work_.head(rank_ls);
  w = rhs.head(rank_ls);
  qr_ls_.packed().topLeftCorner(rank_ls, rank_ls).triangularView<Eigen::Upper>().solveInPlace(w);
  auto y = y_.head(k);
  y.setZero();
  const auto& perm_ls = qr_ls_.permutation();
  for (int c = 0; c < rank_ls; ++c) y[perm_ls[c]] = w[c];
  qr_.applyQ(y);
  auto xbar = xbar_.head(n_);
  if (identity_) xbar += y;
  else xbar.noalias() += Z_.leftCols(k) * y;
  // Freeze the retained directions: Z ← (Z Q)(:, rank…).
  if (!freeze) {
    k_ = k - rank;
    return;
  }
  k_ = detail::freezeLevel(qr_, rank, k, identity_, Z_, Zs_, N_, work_);
  identity_ = false;
}

Status Ehqp::solve(const Problem& problem, Eigen::VectorXd& x) {
  last_ = solveLevels(problem, x);
  return last_;
}

Status Ehqp::solveLevels(const Problem& problem, Eigen::VectorXd& x) {
  if (!shapeMatches(problem)) return Status::InvalidProblem;
  const int n = n_, levels = static_cast<int>(level_rows_.size());
  for (const Level& L : problem.levels)
    if (!L.A.allFinite() || !L.b.allFinite() || !L.W.allFinite()) return Status::InvalidProblem;
  auto xbar = xbar_.head(n);
  xbar.setZero();
  k_ = n;
  identity_ = true;

  // The equality rows of every constraint block, as one level above the tasks.
  int me = 0;
  auto gather = [&](const LinearConstraints& c) {
    for (int t = 0; t < c.rows(); ++t) {
      if (c.lower[t] != c.upper[t]) continue;
      if (!std::isfinite(c.lower[t]) || !c.C.row(t).allFinite()) return false;
      M_.row(me).head(n) = c.C.row(t);
      t_[me] = c.lower[t];
      ++me;
    }
    return true;
  };
  if (!gather(problem.global)) return Status::InvalidProblem;
  for (const Level& L : problem.levels)
    if (!gather(L.constraints)) return Status::InvalidProblem;
  step(me, M_.topRows(me).norm(), levels > 0);  // x̄ = 0 and Z = I here, so M and t are already C and b

  for (int i = 0; i < levels; ++i) {
    const Level& L = problem.levels[i];
    const int r = level_rows_[i], k = k_;
    auto& root = weights_[i];
    if (!root.compute(L.W)) return Status::InvalidProblem;
    if (r > 0 && k > 0) {
      auto t = t_.head(r);
      t = L.b;
      t.noalias() -= L.A * xbar;
      auto M = M_.topLeftCorner(r, k);
      auto AZ = root.identity() ? M : AZ_.topLeftCorner(r, k);
      if (identity_) AZ = L.A;
      else sparse_->multiply(L.A, Z_.leftCols(k), AZ);
      if (root.diagonal()) {  // row scaling, O(r·k) instead of O(r²·k)
        M = root.d().head(r).asDiagonal() * AZ;
        t.array() *= root.d().head(r).array();
      } else if (!root.identity()) {
        M.noalias() = root.F() * AZ;
        auto tw = tw_.head(r);
        tw.noalias() = root.F() * t;
        t = tw;
      }
      step(r, root.norm() * L.A.norm(), i + 1 < levels);
    }
    freedom_[i] = k_;
  }
  if (!xbar.allFinite()) return Status::NumericalFailure;
  if (x.size() != n) x.resize(n);
  x = xbar;
  solution_ = xbar;
  return Status::Optimal;
}

}  // namespace mot::solvers

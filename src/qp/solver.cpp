#include "mot/qp/solver.h"

#include <Eigen/Cholesky>
#include <Eigen/Jacobi>
#include <algorithm>
#include <cmath>
#include <limits>

#include "mot/common/math.h"

namespace mot::qp {
namespace {
constexpr std::int8_t kFree = 0, kLowerActive = 1, kUpperActive = 2, kEqualityActive = 3, kSkipped = 4;
// A side that depends on the active rows and is implied by their data, though x reads it violated (rounding
// in x, amplified by a semi-definite H): left out of the rest of this solve's scans, judged by finalCheck.
constexpr std::int8_t kImplied = 5;

bool anyNan(const Eigen::Ref<const Eigen::VectorXd>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isnan(v[i])) return true;
  return false;
}

// Every entry finite (as Eigen's allFinite, in a fraction of the instructions): x·0 is 0 for finite x
// and NaN for ±∞ and NaN, so the vectorised sum of x·0 is 0 exactly when all entries are finite
// (IEEE arithmetic assumed: under -ffast-math the compiler may fold x·0 to 0).
bool allFinite(const Eigen::Ref<const Eigen::MatrixXd>& M) { return M.size() == 0 || (M.array() * 0.0).sum() == 0.0; }

bool sameLowerTriangle(const Eigen::MatrixXd& saved, const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const Eigen::Index n = H.rows();
  for (Eigen::Index j = 0; j < n; ++j)
    if (saved.col(j).segment(j, n - j) != H.col(j).tail(n - j)) return false;
  return true;
}
}  // namespace

struct Solver::Data {
  const Eigen::Ref<const Eigen::MatrixXd>& H;  // H, or M in least-squares form (H = MᵀM + λI)
  const Eigen::Ref<const Eigen::MatrixXd>& A;  // the caller's rows (At_ holds them transposed)
  const Eigen::Ref<const Eigen::VectorXd>& g;
  const Eigen::Ref<const Eigen::VectorXd>& lA;
  const Eigen::Ref<const Eigen::VectorXd>& uA;
  const Eigen::Ref<const Eigen::VectorXd>& l;
  const Eigen::Ref<const Eigen::VectorXd>& u;
  bool bounds;
  bool least_squares;
  double lower(int j, int n) const { return j < n ? l[j] : lA[j - n]; }
  double upper(int j, int n) const { return j < n ? u[j] : uA[j - n]; }
};

Solver::Solver(int n, int m, const Settings& settings) : settings_(settings) { resize(n, m); }

void Solver::resize(int n, int m, int ls_rows) {
  n = std::max(n, 0);
  m = std::max(m, 0);
  ls_rows_cap_ = std::max(ls_rows_cap_, ls_rows);
  n_cap_ = n;
  m_cap_ = m;
  L_.setZero(n, n);
  J_.setZero(n, n);
  R_.setZero(n, n);
  V_.setZero(n, n);
  Hc_.setZero(std::max(n, ls_rows_cap_), n);  // H's lower triangle, or M (least-squares form)
  lsqr_.reserve(n, ls_rows_cap_);
  rf_.setZero(n, std::max(ls_rows_cap_, 1));
  mv_.setZero(ls_rows_cap_);
  factor_valid_ = false;
  At_.setZero(n, m);
  row_abs_.setZero(m);
  // The last Optimal solve's results survive a resize (a failing solve larger than the room grows it first,
  // and solve() keeps the previous solution on failure); the warm start does not.
  const Eigen::VectorXd x_keep = x_out_.head(n_out_), z_keep = z_out_.head(n_out_), y_keep = y_out_.head(m_out_);
  for (Eigen::VectorXd* v : {&x_, &d_, &z_, &r_, &work_, &rd_, &hv_, &hw_, &x_out_, &z_out_, &tau_, &jw_, &jt_, &gk_, &xk_,
                             &farkas_z_})
    v->setZero(n);
  u_.setZero(n + 1);
  s_.setZero(m);
  y_out_.setZero(m);
  farkas_y_.setZero(m);
  certificate_ = false;
  active_.assign(n + 1, 0);
  warm_.assign(n + 1, 0);
  skipped_.assign(n + m, 0);
  state_.assign(n + m, kFree);
  activity_.assign(n + m, Activity::Inactive);
  have_warm_ = false;
  if (n_out_ <= n && m_out_ <= m) {
    x_out_.head(n_out_) = x_keep;
    z_out_.head(n_out_) = z_keep;
    y_out_.head(m_out_) = y_keep;
  } else {
    n_out_ = m_out_ = active_out_ = 0;
  }
}

double Solver::rhs(const Data& data, int id) const {
  const int j = id >> 1;
  return (id & 1) ? -data.upper(j, n_) : data.lower(j, n_);
}

double Solver::normalDot(const Data&, int id, const Eigen::Ref<const Eigen::VectorXd>& v) const {
  const int j = id >> 1;
  const double value = j < n_ ? v[j] : At_.col(j - n_).head(n_).dot(v);
  return (id & 1) ? -value : value;
}

void Solver::computeD(const Data&, int id) {
  const int j = id >> 1;
  auto d = d_.head(n_);
  if (j < n_)
    d = J_.row(j).head(n_).transpose();
  else
    d.noalias() = J_.topLeftCorner(n_, n_).transpose() * At_.col(j - n_).head(n_);
  if (id & 1) d = -d;
}

// Columns a, b of J ← (c·a + s·b, −s·a + c·b), vectorised (Eigen's rotation kernel).
void Solver::rotateColumns(int a, int b, double c, double s) {
  auto ca = J_.col(a).head(n_);
  auto cb = J_.col(b).head(n_);
  Eigen::internal::apply_rotation_in_the_plane(ca, cb, Eigen::JacobiRotation<double>(c, s));
}

// Appends the row whose Jᵀn is in d_: one Householder reflector H maps the tail of d_ below q_ to
// β e₀, and J's trailing columns become J₂H (a matrix-vector product and a rank-1 update, cheaper
// than n − q Givens rotations); the new column of R is the head of d_. The caller has checked that
// the tail is not negligible.
bool Solver::addActive(int id) {
  const int n = n_, len = n - q_;
  if (len <= 0) return false;
  auto tail = d_.segment(q_, len);
  const double norm = tail.norm();
  if (norm == 0.0) return false;
  if (len > 1) {
    const double alpha = tail[0];
    const double beta = alpha >= 0.0 ? -norm : norm;
    const double tau = (beta - alpha) / beta;
    auto v = hv_.head(len);
    v[0] = 1.0;
    v.tail(len - 1) = tail.tail(len - 1) / (alpha - beta);
    auto J2 = J_.block(0, q_, n, len);
    auto w = hw_.head(n);
    w.noalias() = J2 * v;
    J2.noalias() -= (tau * w) * v.transpose();
    tail.setZero();
    tail[0] = beta;
  }
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  active_[q_] = id;
  ++q_;
  return true;
}

// Removes the active row at `position`, shifting R's columns left and restoring the triangle with
// Givens rotations (applied to J as well). u_[q_] (the candidate's multiplier) moves down with it.
void Solver::removeActive(int position) {
  // A side marked implied was implied by the rows active then; without one of them it may not be.
  for (int j = 0; j < n_ + m_; ++j)
    if (state_[j] == kImplied) state_[j] = kFree;
  for (int k = position; k < q_ - 1; ++k) {
    R_.col(k).head(k + 2) = R_.col(k + 1).head(k + 2);
    active_[k] = active_[k + 1];
    u_[k] = u_[k + 1];
  }
  u_[q_ - 1] = u_[q_];
  --q_;
  for (int k = position; k < q_; ++k) {
    const double a = R_(k, k), b = R_(k + 1, k);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h, s = b / h;
    for (int col = k; col < q_; ++col) {
      const double t1 = R_(k, col), t2 = R_(k + 1, col);
      R_(k, col) = c * t1 + s * t2;
      R_(k + 1, col) = -s * t1 + c * t2;
    }
    R_(k + 1, k) = 0.0;
    rotateColumns(k, k + 1, c, s);
  }
}

// x and u for the current active set taken as equalities: with x = Jy, y₁ = R⁻ᵀb_A, y₂ = −J₂ᵀg and
// u = R⁻¹(y₁ + J₁ᵀg) (see Goldfarb–Idnani; JᵀHJ = I).
void Solver::primalDualFromFactor(const Data& data) {
  const int n = n_, q = q_;
  auto y = work_.head(n);
  auto w = jw_.head(n);
  for (int k = 0; k < q; ++k) y[k] = rhs(data, active_[k]);
  if (q > 0) R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(y.head(q));
  applyJt(data.g, w);  // w = Jᵀg
  y.tail(n - q) = -w.tail(n - q);
  if (q > 0) {
    auto uq = u_.head(q);
    uq = y.head(q) + w.head(q);
    R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(uq);
  }
  applyJ(y, x_.head(n));
}

// v ← H_k v for the k-th reflector of a block entered with J implicit (V_'s column k below the diagonal,
// unit leading entry implied, τ in tau_): it acts on v's entries k….
void Solver::applyBlockReflector(int k, Eigen::Ref<Eigen::VectorXd> v) const {
  const int len = n_ - k;
  auto s = v.segment(k, len);
  const auto v_k = V_.col(k).segment(k + 1, len - 1);
  const double f = tau_[k] * (s[0] + v_k.dot(s.tail(len - 1)));
  s[0] -= f;
  s.tail(len - 1) -= f * v_k;
}

// Jᵀv and Jy, from J_ once formed, else from J = J₀ H₀…H_{q−1}.
void Solver::applyJt(const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out) {
  const int n = n_;
  if (j_ready_) {
    out.noalias() = J_.topLeftCorner(n, n).transpose() * v;
    return;
  }
  out = v;
  applyJ0t(out);
  for (int k = 0; k < q_; ++k) applyBlockReflector(k, out);
}

void Solver::applyJ(Eigen::Ref<Eigen::VectorXd> y, Eigen::Ref<Eigen::VectorXd> out) {
  const int n = n_;
  if (j_ready_) {
    out.noalias() = J_.topLeftCorner(n, n) * y;
    return;
  }
  for (int k = q_ - 1; k >= 0; --k) applyBlockReflector(k, y);
  out = y;
  applyJ0(out);
}

// J₀ is the J before any row enters: L⁻ᵀ (H = LLᵀ), or in least-squares form Q·diag(L_r⁻ᵀ, μ^{-1/2}I)
// from MᵀP = Q[R; 0] and L_rL_rᵀ = RRᵀ + μI (μ = max(λ, ε)), since then H = Q·diag(RRᵀ + μI, μI)·Qᵀ.
void Solver::applyJ0t(Eigen::Ref<Eigen::VectorXd> v) const {
  const int n = n_;
  if (!ls_) {
    L_.topLeftCorner(n, n).triangularView<Eigen::Lower>().solveInPlace(v);
    return;
  }
  lsqr_.applyQt(v);
  const int p = ls_p_;
  if (p > 0) L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().solveInPlace(v.head(p));
  v.tail(n - p) *= ls_scale_;
}

void Solver::applyJ0(Eigen::Ref<Eigen::VectorXd> y) const {
  const int n = n_;
  if (!ls_) {
    L_.topLeftCorner(n, n).triangularView<Eigen::Lower>().transpose().solveInPlace(y);
    return;
  }
  const int p = ls_p_;
  if (p > 0) L_.topLeftCorner(p, p).triangularView<Eigen::Lower>().transpose().solveInPlace(y.head(p));
  y.tail(n - p) *= ls_scale_;
  lsqr_.applyQ(y);
}

// Enters constraint id while J is implicit: d = Qᵀ L⁻¹ n, the same vector computeD gives with a formed
// J, and the same dependency test as the dual iterations; its reflector is stored instead of applied to J.
bool Solver::addActiveBlock(const Data& data, int id, double dep_tol) {
  const int n = n_, j = id >> 1;
  if (q_ >= n) return false;
  auto d = V_.col(q_).head(n);
  const double sign = (id & 1) ? -1.0 : 1.0;
  if (j < n && !ls_) {
    // L⁻¹eⱼ vanishes above j.
    d.head(j).setZero();
    auto t = d.tail(n - j);
    t.setZero();
    t[0] = sign;
    L_.block(j, j, n - j, n - j).triangularView<Eigen::Lower>().solveInPlace(t);
  } else {
    if (j < n) {
      d.setZero();
      d[j] = sign;
    } else {
      d = sign * At_.col(j - n).head(n);
    }
    applyJ0t(d);
  }
  for (int k = 0; k < q_; ++k) applyBlockReflector(k, d);
  (void)data;
  const int len = n - q_;
  auto tail = d.segment(q_, len);
  const double norm = tail.norm();
  if (norm <= dep_tol * d.norm() || norm == 0.0) return false;
  R_.col(q_).head(q_) = d.head(q_);
  if (len > 1) {
    const double alpha = tail[0];
    const double beta = alpha >= 0.0 ? -norm : norm;
    tau_[q_] = (beta - alpha) / beta;
    tail.tail(len - 1) /= (alpha - beta);
    R_(q_, q_) = beta;
  } else {
    tau_[q_] = 0.0;
    R_(q_, q_) = tail[0];
  }
  active_[q_] = id;
  ++q_;
  return true;
}

// Forms J for the dual iterations (which update J in place): J = L⁻ᵀ, then the active rows enter again
// one by one with Jᵀn from this J, so that JᵀN = [R; 0] holds to rounding for the J that the steps use
// (an explicit L⁻ᵀ and the triangular solves of the block differ by cond(L)·eps, which a semi-definite
// H makes large). In least-squares form J₀ = Q·diag(L_r⁻ᵀ, μ^{-1/2}I) is orthogonal but for an r x r
// triangle, so the block's reflectors are applied to the explicit J₀ as they stand (J = J₀H₀…H_{q−1},
// R unchanged), without re-entering the rows. Returns false if J is not finite; a row whose normal now
// tests dependent leaves the active set (sets *changed).
bool Solver::materializeJ(const Data& data, bool* changed) {
  const int n = n_;
  auto J = J_.topLeftCorner(n, n);
  J.setIdentity();
  if (!ls_) {
    L_.topLeftCorner(n, n).triangularView<Eigen::Lower>().transpose().solveInPlace(J);  // J = L⁻ᵀ
  } else {
    // J = Q̂·diag(L_r⁻ᵀ, μ^{-1/2}I): Q̂ formed, its first p columns times L_r⁻ᵀ, the others scaled.
    const int p = ls_p_;
    lsqr_.formQ(J, hw_.head(n));
    if (p > 0)
      L_.topLeftCorner(p, p).transpose().triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(J.leftCols(p));
    J.rightCols(n - p) *= ls_scale_;
  }
  j_ready_ = true;
  if (ls_) {
    for (int k = 0; k < q_; ++k) {
      const int len = n - k;
      if (len < 2 || tau_[k] == 0.0) continue;
      const auto v = V_.col(k).segment(k + 1, len - 1);
      auto block = J.rightCols(len);
      auto w = hw_.head(n);
      w = block.col(0);
      w.noalias() += block.rightCols(len - 1) * v;
      w *= tau_[k];
      block.col(0) -= w;
      block.rightCols(len - 1).noalias() -= w * v.transpose();
    }
    return J.allFinite();
  }
  if (!J.allFinite()) return false;
  const int count = q_;
  const int equalities = me_;
  q_ = 0;
  int kept_equalities = 0;
  for (int k = 0; k < count; ++k) {
    const int id = active_[k];
    const double uk = u_[k];
    computeD(data, id);
    const double tail = d_.segment(q_, n - q_).norm();
    const bool ok = q_ < n && tail > settings_.dependency_tolerance * d_.head(n).norm() && tail != 0.0;
    if (ok && addActive(id)) {
      u_[q_ - 1] = uk;
      if (k < equalities) ++kept_equalities;
      continue;
    }
    *changed = true;
    const int j = id >> 1;
    if (k < equalities) {
      state_[j] = kSkipped;
      skipped_[skipped_count_++] = j;
    } else {
      state_[j] = kFree;
    }
  }
  me_ = kept_equalities;
  return true;
}

void Solver::multiplyH(const Data& data, const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> out) {
  if (data.least_squares) {
    auto Mv = mv_.head(data.H.rows());
    Mv.noalias() = data.H * v;
    out.noalias() = data.H.transpose() * Mv;
    out += ls_mu_ * v;
    return;
  }
  // The lower triangle only, column by column (H is column-major).
  const Eigen::Index n = v.size();
  out.setZero();
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto column = data.H.col(j);
    double sum = column[j] * v[j];
    for (Eigen::Index i = j + 1; i < n; ++i) {
      out[i] += column[i] * v[j];
      sum += column[i] * v[i];
    }
    out[j] += sum;
  }
  out += shift_ * v;
}

void Solver::addNormalTo(const Data&, int id, double alpha, Eigen::Ref<Eigen::VectorXd> v) const {
  const int j = id >> 1;
  if (id & 1) alpha = -alpha;
  if (j < n_)
    v[j] += alpha;
  else
    v += alpha * At_.col(j - n_).head(n_);
}

// One step of iterative refinement of the KKT system of the current active set, with the same
// factors: the dual method's x = Jy loses about cond(H)·eps, which matters when H is only
// semi-definite (J ~ ε^{-1/2}); each step gains the same factor back.
double Solver::refine(const Data& data) {
  const int n = n_, q = q_;
  auto x = x_.head(n);
  auto rd = rd_.head(n);
  multiplyH(data, x, rd);
  const double scale = 1.0 + rd.lpNorm<Eigen::Infinity>() + data.g.lpNorm<Eigen::Infinity>();
  rd += data.g;
  for (int k = 0; k < q; ++k) addNormalTo(data, active_[k], -u_[k], rd);
  double residual = rd.lpNorm<Eigen::Infinity>() / scale;
  auto y = work_.head(n);
  for (int k = 0; k < q; ++k) {
    const double b = rhs(data, active_[k]);
    y[k] = b - normalDot(data, active_[k], x);
    residual = std::max(residual, std::abs(y[k]) / std::max(1.0, std::abs(b)));
  }
  // At rounding level x stays as measured: a correction from a residual this small is noise, and on an
  // ill-conditioned H (‖J‖ ~ μ^{-1/2}) noise that can move an active row by 1e-4 after its last check.
  if (residual <= 1e-14) return residual;
  if (q > 0) R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().transpose().solveInPlace(y.head(q));
  auto w = jw_.head(n);
  applyJt(rd, w);
  y.tail(n - q) = -w.tail(n - q);
  if (q > 0) {
    auto du = r_.head(q);
    du = y.head(q) + w.head(q);
    R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(du);
    u_.head(q) += du;
  }
  auto dx = jt_.head(n);
  applyJ(y, dx);
  x += dx;
  return residual;
}

bool Solver::prepareFactor(const Data& data) {
  const int n = n_;
  j_ready_ = false;  // J = J₀ (times the reflectors of the rows entered) is formed when needed
  if (data.least_squares) {
    // MᵀP = Q[R; 0], then L_r = chol(RRᵀ + μI) in L_'s top-left p × p corner.
    // μ = max(λ, ε): ε is the least curvature the factor gets, and a λ of at least ε already gives it, so
    // a regularised level (iHQP's λ = 1e-8) is factored as it is. shift_ = μ − λ is what the proximal
    // passes remove.
    ls_mu_ = std::max(ls_lambda_, settings_.regularization);
    shift_ = ls_mu_ - ls_lambda_;
    if (!(ls_mu_ > 0.0) || !std::isfinite(ls_mu_)) return false;
    ls_scale_ = 1.0 / std::sqrt(ls_mu_);
    lsqr_.computeTranspose(data.H, 0.0);
    const int p = ls_p_ = lsqr_.rank();
    if (p == 0) return true;
    auto Rf = rf_.topLeftCorner(p, lsqr_.cols());
    Rf = lsqr_.packed().topRows(p).triangularView<Eigen::Upper>();
    auto Lr = L_.topLeftCorner(p, p);
    Lr.setZero();
    Lr.selfadjointView<Eigen::Lower>().rankUpdate(Rf);
    Lr.diagonal().array() += ls_mu_;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Lr);
    if (llt.info() != Eigen::Success) return false;
    return Lr.diagonal().allFinite();
  }
  // A semi-definite H of large norm has rounding-size eigenvalues (about n·eps·max H_ii) that can be
  // negative, below ε: then the shift grows to a multiple of that rounding until H + shift·I factors.
  // The proximal passes remove whatever the shift is, so only their count depends on it. ε = 0 asks for
  // the factor of H itself: no growth, a semi-definite H is then a NumericalFailure.
  auto L = L_.topLeftCorner(n, n);
  const double diagonal = n > 0 ? data.H.diagonal().cwiseAbs().maxCoeff() : 0.0;
  const double rounding = 4.0 * (n + 1) * std::numeric_limits<double>::epsilon() * diagonal;
  shift_ = settings_.regularization;
  for (int attempt = 0; attempt < 4; ++attempt) {
    L.triangularView<Eigen::Lower>() = data.H.triangularView<Eigen::Lower>();
    L.diagonal().array() += shift_;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L);
    if (llt.info() == Eigen::Success) return L.diagonal().allFinite();
    if (!(shift_ > 0.0) || !(rounding > 0.0) || !std::isfinite(rounding)) return false;
    shift_ = std::max(shift_ * 100.0, rounding * std::pow(100.0, attempt));
  }
  return false;
}

Status Solver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                     const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u) {
  const Eigen::Index n = H.rows();
  const Eigen::Map<const Eigen::MatrixXd> A(nullptr, 0, n);
  const Eigen::Map<const Eigen::VectorXd> empty(nullptr, 0);
  return solve(H, g, A, empty, empty, l, u);
}

Status Solver::solveLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& M, double lambda,
                                 const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::VectorXd>& l,
                                 const Eigen::Ref<const Eigen::VectorXd>& u) {
  const Eigen::Index n = M.cols();
  const Eigen::Map<const Eigen::MatrixXd> A(nullptr, 0, n);
  const Eigen::Map<const Eigen::VectorXd> empty(nullptr, 0);
  return solveLeastSquares(M, lambda, g, A, empty, empty, l, u);
}

Status Solver::solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                     const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lA,
                     const Eigen::Ref<const Eigen::VectorXd>& uA, const Eigen::Ref<const Eigen::VectorXd>& l,
                     const Eigen::Ref<const Eigen::VectorXd>& u) {
  iterations_ = 0;
  if (H.cols() != H.rows()) return status_ = Status::InvalidProblem;
  return solveImpl(H, false, g, A, lA, uA, l, u);
}

Status Solver::solveLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& M, double lambda,
                                 const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& A,
                                 const Eigen::Ref<const Eigen::VectorXd>& lA, const Eigen::Ref<const Eigen::VectorXd>& uA,
                                 const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u) {
  iterations_ = 0;
  if (!(lambda >= 0.0) || !std::isfinite(lambda)) return status_ = Status::InvalidProblem;
  ls_lambda_ = lambda;
  return solveImpl(M, true, g, A, lA, uA, l, u);
}

Status Solver::solveImpl(const Eigen::Ref<const Eigen::MatrixXd>& H, bool least_squares,
                         const Eigen::Ref<const Eigen::VectorXd>& g, const Eigen::Ref<const Eigen::MatrixXd>& A,
                         const Eigen::Ref<const Eigen::VectorXd>& lA, const Eigen::Ref<const Eigen::VectorXd>& uA,
                         const Eigen::Ref<const Eigen::VectorXd>& l, const Eigen::Ref<const Eigen::VectorXd>& u) {
  certificate_ = false;
  const Eigen::Index n = H.cols(), m = A.rows(), rows_h = H.rows();
  const bool sizes_ok = g.size() == n && (A.cols() == n || m == 0) && lA.size() == m &&
                        uA.size() == m && l.size() == u.size() && (l.size() == n || l.size() == 0);
  if (!sizes_ok) return status_ = Status::InvalidProblem;
  if (!allFinite(H) || !g.allFinite() || !allFinite(A) || anyNan(lA) || anyNan(uA) || anyNan(l) || anyNan(u))
    return status_ = Status::InvalidProblem;
  if (n > n_cap_ || m > m_cap_) resize(static_cast<int>(std::max<Eigen::Index>(n, n_cap_)),
                                       static_cast<int>(std::max<Eigen::Index>(m, m_cap_)));
  if (least_squares && rows_h > ls_rows_cap_) {
    // Room for M's rows too (the first solve of a size allocates; later ones do not).
    ls_rows_cap_ = static_cast<int>(rows_h);
    resize(n_cap_, m_cap_);
  }
  const bool bounds = l.size() == n && n > 0;
  // Contradictory sides: no factorisation needed to know.
  for (Eigen::Index i = 0; i < m; ++i)
    if (lA[i] > uA[i] || lA[i] == kInf || uA[i] == -kInf) return status_ = Status::Infeasible;
  if (bounds)
    for (Eigen::Index i = 0; i < n; ++i)
      if (l[i] > u[i] || l[i] == kInf || u[i] == -kInf) return status_ = Status::Infeasible;

  // The factors of the last Optimal solve stay valid for the next one if H, A, ε and the tolerance are
  // the same (bitwise): At_ and Hc_ still hold that solve's A and H.
  // In least-squares form Hc_ holds M (its rows, λ and the form must match too).
  same_factor_inputs_ = factor_valid_ && n == n_ && m == m_ && factor_eps_ == settings_.regularization &&
                        factor_dep_tol_ == settings_.dependency_tolerance && least_squares == factor_ls_ &&
                        (!least_squares || (rows_h == factor_rows_ && ls_lambda_ == factor_lambda_)) &&
                        (m == 0 || At_.topLeftCorner(n, m) == A.transpose()) &&
                        (least_squares ? Hc_.topLeftCorner(rows_h, n) == H : sameLowerTriangle(Hc_, H));
  factor_valid_ = false;
  n_ = static_cast<int>(n);
  m_ = static_cast<int>(m);
  ls_ = least_squares;
  if (m > 0 && !same_factor_inputs_) {
    At_.topLeftCorner(n, m) = A.transpose();
    row_abs_.head(m) = At_.topLeftCorner(n, m).cwiseAbs().colwise().sum().transpose();
  }
  Data data{H, A, g, lA, uA, l, u, bounds, least_squares};
  Status status = run(data);
  passes_ = 0;
  if (status == Status::Optimal) {
    keepFactor(data);
    status = proximalPasses(data);
  }
  status_ = status;
  if (status == Status::Optimal) storeResults(data);
  return status;
}

// After an Optimal run: the factors, H (or M) and the active set stay for the next solve of the same
// shape (factor reuse and warm start) and for the proximal passes of this one.
void Solver::keepFactor(const Data& data) {
  const int rows_h = static_cast<int>(data.H.rows());
  if (!same_factor_inputs_) {
    if (data.least_squares)
      Hc_.topLeftCorner(rows_h, n_) = data.H;
    else
      Hc_.topLeftCorner(n_, n_).triangularView<Eigen::Lower>() = data.H.triangularView<Eigen::Lower>();
  }
  factor_valid_ = true;
  factor_ls_ = data.least_squares;
  factor_rows_ = rows_h;
  factor_lambda_ = ls_lambda_;
  factor_eps_ = settings_.regularization;
  factor_dep_tol_ = settings_.dependency_tolerance;
  warm_count_ = 0;
  for (int k = me_; k < q_; ++k) warm_[warm_count_++] = active_[k];
  have_warm_ = true;
  warm_n_ = n_;
  warm_m_ = m_;
  warm_bounds_ = static_cast<int>(data.bounds);
}

// The run solved the factored problem, whose H carries shift_ = ε more curvature than the real one.
// Proximal point: x_{k+1} = argmin ½xᵀ(H + εI)x + (g − εx_k)ᵀx over the same constraints has the real
// problem's solutions as fixed points, and its real dual residual is exactly ε(x_k − x_{k+1}). Each pass
// reuses the factors and starts from the last active set, so it costs a back-substitution when the active
// set holds. The passes stop when the real problem's check passes (finalCheck).
Status Solver::proximalPasses(const Data& data) {
  double previous_step = kInf;
  int stalled = 0;
  for (;;) {
    if (finalCheck(data)) return Status::Optimal;
    if (passes_ >= settings_.max_proximal_passes) return Status::NumericalFailure;
    const int n = n_;
    xk_.head(n) = x_.head(n);
    gk_.head(n) = data.g - shift_ * x_.head(n);
    const Eigen::Ref<const Eigen::VectorXd> gk(gk_.head(n));
    const Data pass{data.H, data.A, gk, data.lA, data.uA, data.l, data.u, data.bounds, data.least_squares};
    ++passes_;
    in_pass_ = true;
    same_factor_inputs_ = true;
    const Status status = run(pass);
    in_pass_ = false;
    if (status != Status::Optimal) return status;
    keepFactor(pass);
    // Proximal steps never grow (the proximal map is firmly non-expansive); steps that stop shrinking while
    // the check still fails are a drift along a direction of zero curvature: the real problem is unbounded.
    const double step = (x_.head(n) - xk_.head(n)).lpNorm<Eigen::Infinity>();
    stalled = step >= 0.999 * previous_step && step > 0.0 ? stalled + 1 : 0;
    previous_step = step;
    if (stalled >= 3 && !finalCheck(data)) {
      // Unbounded needs the drift d = x_{k+1} − x_k to be a direction of zero curvature of the real H. With
      // curvature well above the shift's along it (a definite but ill-conditioned H: MPC problems of cond
      // 1e12 stalled so), the drift is numerical, not the problem's: NumericalFailure, not Unbounded.
      auto d = gk_.head(n);
      d = x_.head(n) - xk_.head(n);
      auto hd = hv_.head(n);
      multiplyH(data, d, hd);
      hd -= shift_ * d;
      const double curvature = d.dot(hd) / d.squaredNorm();
      return curvature <= 100.0 * shift_ ? Status::Unbounded : Status::NumericalFailure;
    }
  }
}

// The real problem's optimality conditions at (x_, u_): every side within the feasibility tolerance (active
// ones too: an active row is assumed met, refinement may leave it off), and the dual residual
// Hx + g + Aᵀy + z (the real H) within the optimality tolerance; in absolute mode also the duality gap.
// Multipliers are ≥ 0 on active sides and 0 elsewhere by construction.
bool Solver::finalCheck(const Data& data) {
  const int n = n_, m = m_;
  const bool absolute = settings_.absolute_tolerances;
  const double feas_tol = settings_.feasibility_tolerance;
  auto x = x_.head(n);
  auto side = [&](double b) { return absolute ? feas_tol : feas_tol * std::max(1.0, std::abs(b)); };
  if (m > 0) s_.head(m).noalias() = data.A * x;
  const int first = data.bounds ? 0 : n;
  for (int j = first; j < n + m; ++j) {
    if (state_[j] == kSkipped) continue;  // checked for consistency at the end of run()
    const double value = j < n ? x[j] : s_[j - n];
    const double lo = data.lower(j, n), hi = data.upper(j, n);
    if (lo > -kInf && lo - value > side(lo)) return false;
    if (hi < kInf && value - hi > side(hi)) return false;
  }
  auto hx = rd_.head(n);
  multiplyH(data, x, hx);
  hx -= shift_ * x;  // the real H
  auto normals = hw_.head(n);
  normals.setZero();
  double complementarity = 0.0, multiplier_size = 0.0;
  for (int k = 0; k < q_; ++k) {
    addNormalTo(data, active_[k], -u_[k], normals);  // Aᵀy + z
    const int j = active_[k] >> 1;
    multiplier_size = std::max(multiplier_size, std::abs(u_[k]) * (j < n ? 1.0 : At_.col(j - n).head(n).lpNorm<Eigen::Infinity>()));
    // y_k (b_k − a_kᵀx) with y = −σu, b = σ·rhs, aᵀx = σ·normalDot: u (normalDot − rhs).
    complementarity += u_[k] * (normalDot(data, active_[k], x) - rhs(data, active_[k]));
  }
  const double scale = absolute ? 1.0
                                : std::max({1.0, hx.lpNorm<Eigen::Infinity>(), data.g.lpNorm<Eigen::Infinity>(),
                                            multiplier_size});
  // Σ|x_i|(|Hx|_i + |g_i| + |Aᵀy + z|_i): what rounding of the dual residual's terms can reach the gap.
  const double reach = (x.cwiseAbs().array() * (hx.cwiseAbs() + data.g.cwiseAbs() + normals.cwiseAbs()).array()).sum();
  hx += data.g + normals;
  if (!(hx.lpNorm<Eigen::Infinity>() <= settings_.optimality_tolerance * scale)) return false;
  if (!absolute) return true;
  // The duality gap xᵀHx + gᵀx + Σ y·b equals xᵀ(Hx + g + Aᵀy + z) + Σ y_k (b_k − a_kᵀx) at any x: computed
  // that way it is a sum of small terms, not a difference of ones as large as xᵀHx. What rounding leaves
  // in the dual residual (eps times its terms) still reaches the gap through x: Optimal only where the
  // gap is below the tolerance with that margin (without it, 9 of 40 large-norm answers read 1e-9 here
  // and 1e-9 to 1.5e-8 in a long-double evaluation).
  const double gap = x.dot(hx) + complementarity;
  const double margin = 4.0 * std::numeric_limits<double>::epsilon() * reach;
  return std::abs(gap) + margin <= settings_.optimality_tolerance;
}

// The dual active-set method (Goldfarb–Idnani), in its phases: keep or rebuild the factors and the
// equalities (enterEqualities), a valid starting pair (startingPair), the skipped equalities' consistency
// (inconsistent), then dual iterations on the most violated side (mostViolated, addViolated) until none
// is left and the polished answer holds.
Status Solver::run(const Data& data) {
  const int n = n_;
  const bool warm = (settings_.warm_start || in_pass_) && have_warm_ && warm_n_ == n && warm_m_ == m_ &&
                    warm_bounds_ == static_cast<int>(data.bounds);
  if (canReuseFactors(data, warm)) {
    const int first = data.bounds ? 0 : n;
    for (int j = first; j < n + m_; ++j)
      if (state_[j] == kImplied) state_[j] = kFree;  // implied for the last solve's data only
  } else if (const Status s = enterEqualities(data, warm); s != Status::Optimal) {
    return s;
  }
  if (const Status s = startingPair(data); s != Status::Optimal) return s;
  // With J implicit, an overflow in L⁻¹ shows here (prepareFactor checked J itself before).
  if (!x_.head(n).allFinite()) return Status::NumericalFailure;
  // A skipped equality depends on earlier ones: consistent or the problem is infeasible. The test is
  // loose here because x can be huge while H is only semi-definite and few rows are active; the strict
  // test is repeated at the solution.
  if (inconsistent(data, 1e3)) return Status::Infeasible;

  auto x = x_.head(n);
  int refinements = 0, rescues = 0;
  for (;;) {
    const int p = mostViolated(data);
    if (p < 0) {
      // Converged: polish x and u, then look again (a polished x may reveal a violated row).
      // A residual already at rounding level means the correction just applied changed nothing
      // that a new scan could see; otherwise scan again (up to 4 corrections for semi-definite H).
      const bool measured = refinements < 4;
      const double residual = measured ? refine(data) : 0.0;
      ++refinements;
      if (residual > 1e-14) continue;
      for (int k = me_; k < q_; ++k) u_[k] = std::max(u_[k], 0.0);
      if (!x.allFinite() || !u_.head(q_).allFinite()) return Status::NumericalFailure;
      return inconsistent(data, 0.0) ? Status::Infeasible : Status::Optimal;
    }
    if (!j_ready_) {
      bool changed = false;
      if (!materializeJ(data, &changed)) return Status::NumericalFailure;
      if (changed) {
        if (const Status s = startingPair(data); s != Status::Optimal) return s;
        continue;
      }
    }
    if (const Status s = addViolated(data, p, rescues); s != Status::Optimal) return s;
  }
}

// Same H and A as the last Optimal solve, same equality pattern, every warm row still finite: its
// final factors (J or L with the reflectors, R) are those of exactly the block a warm start would enter
// now, so they, the active set and the skipped equalities are kept and only x, u are recomputed.
bool Solver::canReuseFactors(const Data& data, bool warm) const {
  const int n = n_, first = data.bounds ? 0 : n;
  bool reuse = warm && same_factor_inputs_;
  for (int j = first; j < n + m_ && reuse; ++j) {
    const bool equality = data.lower(j, n) == data.upper(j, n);
    reuse = equality == (state_[j] == kEqualityActive || state_[j] == kSkipped);
  }
  for (int k = me_; k < q_ && reuse; ++k) reuse = std::isfinite(rhs(data, active_[k]));
  return reuse;
}

// Factors H afresh and enters the equalities, then (warm) the last solution's active rows. A dependent
// equality is skipped and checked for consistency later (inconsistent).
Status Solver::enterEqualities(const Data& data, bool warm) {
  const int n = n_, total = n + m_, first = data.bounds ? 0 : n;
  if (!prepareFactor(data)) return Status::NumericalFailure;
  for (int j = 0; j < total; ++j) state_[j] = kFree;
  q_ = 0;
  skipped_count_ = 0;
  // A warm start enters its block with J implicit (a QR of L⁻¹N, see addActiveBlock) and forms J only
  // if a dual step or a drop needs it. A cold start with equalities forms J = L⁻ᵀ now, as its dual
  // steps will (entering equalities implicitly and then forming J changes borderline dependency
  // decisions on semi-definite H); without equalities nothing enters before the first dual step, so J
  // waits for it: most control cycles need none, their unconstrained optimum meets every row.
  bool any_equality = false;
  for (int j = first; j < total && !any_equality; ++j) any_equality = data.lower(j, n) == data.upper(j, n);
  if (!(warm && warm_count_ > 0) && any_equality) {
    bool changed = false;
    if (!materializeJ(data, &changed)) return Status::NumericalFailure;
  }
  for (int j = first; j < total; ++j) {
    if (data.lower(j, n) != data.upper(j, n)) continue;
    if (tryAdd(data, 2 * j)) {
      state_[j] = kEqualityActive;
    } else {
      state_[j] = kSkipped;
      skipped_[skipped_count_++] = j;
    }
  }
  me_ = q_;
  if (warm) {
    for (int k = 0; k < warm_count_; ++k) {
      const int id = warm_[k], j = id >> 1;
      if (state_[j] != kFree || !std::isfinite(rhs(data, id))) continue;
      if (tryAdd(data, id)) state_[j] = (id & 1) ? kUpperActive : kLowerActive;
    }
  }
  return Status::Optimal;
}

// Adds side `id` to the active set unless its normal depends on the active ones.
bool Solver::tryAdd(const Data& data, int id) {
  const int n = n_;
  if (!j_ready_) return addActiveBlock(data, id, settings_.dependency_tolerance);
  computeD(data, id);
  const double tail = d_.segment(q_, n - q_).norm();
  if (q_ >= n || tail <= settings_.dependency_tolerance * d_.head(n).norm() || tail == 0.0) return false;
  return addActive(id);
}

// x and u for the active set as equalities; rows whose multipliers have the wrong sign (warm rows at
// new data) leave, most negative first, until (x, u) is a valid starting pair for the dual method.
Status Solver::startingPair(const Data& data) {
  primalDualFromFactor(data);
  while (q_ > me_) {
    int worst = -1;
    double most = 0.0;
    for (int k = me_; k < q_; ++k)
      if (u_[k] < most) {
        most = u_[k];
        worst = k;
      }
    if (worst < 0) break;
    if (!j_ready_) {
      bool changed = false;
      if (!materializeJ(data, &changed)) return Status::NumericalFailure;
      if (changed) {
        primalDualFromFactor(data);
        continue;
      }
    }
    state_[active_[worst] >> 1] = kFree;
    u_[q_] = 0.0;
    removeActive(worst);
    primalDualFromFactor(data);
    if (++iterations_ > settings_.max_iterations) return Status::IterationLimit;
  }
  return Status::Optimal;
}

// A normal that depends on the active ones is N r over their normals (r = R⁻¹d, in r_ after computeD and
// the triangular solve, as a dual step computes it): with the active rows at their sides its value is
// Σ r_k b_k. Whether b is within the tolerance of that value (`at_least`: or above it) is a question of
// the data, which x cannot answer once it is huge or carries amplified rounding (FOUND 7, 8).
bool Solver::impliedByActive(const Data& data, double b, bool at_least) const {
  double value = 0.0, size = 0.0;
  for (int i = 0; i < q_; ++i) {
    const double term = r_[i] * rhs(data, active_[i]);
    value += term;
    size = std::max(size, std::abs(term));
  }
  const double tol = 10.0 * settings_.feasibility_tolerance * std::max({1.0, std::abs(b), size});
  return at_least ? value >= b - tol : std::abs(value - b) <= tol;
}

// Whether a skipped equality is violated. Either test allows the rounding that a_jᵀx carries at this x:
// the active rows it depends on are met to rounding of their own size, and the dot product adds its own,
// both about eps·Σ|a_ji x_i| (with ε-bounded H, x can reach 1e9 and that 1e-6: a duplicate read as
// inconsistent made a feasible problem Infeasible; tests/qp/fuzz_findings_test.cpp, FOUND 5).
bool Solver::inconsistent(const Data& data, double scale_with_x) {
  const int n = n_;
  const double feas_tol = settings_.feasibility_tolerance, dep_tol = settings_.dependency_tolerance;
  const auto xv = x_.head(n);
  const double x_norm = xv.lpNorm<Eigen::Infinity>();
  for (int k = 0; k < skipped_count_; ++k) {
    const int j = skipped_[k];
    const double b = data.lower(j, n);
    const double value = normalDot(data, 2 * j, xv);
    const double a_norm = j < n ? 1.0 : At_.col(j - n).head(n).lpNorm<Eigen::Infinity>();
    const double scale = std::max({1.0, std::abs(b), scale_with_x * a_norm * x_norm});
    const double magnitude = j < n ? std::abs(xv[j]) : At_.col(j - n).head(n).cwiseAbs().dot(xv.cwiseAbs());
    const double rounding = 4.0 * (n + 1) * std::numeric_limits<double>::epsilon() * magnitude;
    if (std::abs(value - b) <= 10.0 * feas_tol * scale + rounding) continue;
    // At a huge x the active rows themselves are met only to a conditioning multiple of that rounding, and
    // x says nothing: judge the data instead. The row is a_j = Σ r_k n_k over the active normals (r = R⁻¹d,
    // as a dual step computes it), so it is consistent when b_j = Σ r_k b_k (FOUND 7).
    if (!j_ready_ || q_ == 0) return true;
    computeD(data, 2 * j);
    const double tail = q_ < n ? d_.segment(q_, n - q_).norm() : 0.0;
    if (!(tail <= dep_tol * d_.head(n).norm())) return true;
    r_.head(q_) = d_.head(q_);
    R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
    if (!impliedByActive(data, b, false)) return true;
  }
  return false;
}

// The most violated free side at x (id 2j + side), −1 if none.
int Solver::mostViolated(const Data& data) {
  const int n = n_, m = m_, first = data.bounds ? 0 : n;
  const double feas_tol = settings_.feasibility_tolerance;
  const bool absolute = settings_.absolute_tolerances;  // the scan measures violations as the final check does
  const auto x = x_.head(n);
  // A x from the caller's column-major A: a column-by-column product, which Eigen does several
  // times faster at these sizes than the dot products of Aᵀ's columns.
  if (m > 0) s_.head(m).noalias() = data.A * x;
  int p = -1;
  double worst = 0.0;
  // A side violated by no more than a_jᵀx's rounding at this x (about eps·Σ|a_ji|·‖x‖∞ for the product
  // and for the active rows it may depend on) is not chased: with ε-bounded H x can reach 1e9, where a
  // row that depends on active ones reads violated by 1e-5, no step exists, and the dual method would
  // call a feasible problem Infeasible (tests/qp/fuzz_findings_test.cpp, FOUND 6). Such a side is left
  // to finalCheck, which checks every side of every answer.
  const double rounding = 4.0 * (n + 1) * std::numeric_limits<double>::epsilon() * x.lpNorm<Eigen::Infinity>();
  for (int j = first; j < n + m; ++j) {
    if (state_[j] != kFree) continue;
    const double value = j < n ? x[j] : s_[j - n];
    const double lo = data.lower(j, n), hi = data.upper(j, n);
    const double sl = absolute ? 1.0 : std::max(1.0, std::abs(lo)), su = absolute ? 1.0 : std::max(1.0, std::abs(hi));
    const double vl = lo > -kInf ? (lo - value) / sl : 0.0;
    const double vu = hi < kInf ? (value - hi) / su : 0.0;
    if (std::max(vl, vu) <= feas_tol) continue;
    const double allowance = rounding * (j < n ? 1.0 : row_abs_[j - n]);
    if (vl > feas_tol && vl - allowance / sl > feas_tol && vl > worst) {
      worst = vl;
      p = 2 * j;
    } else if (vu > feas_tol && vu - allowance / su > feas_tol && vu > worst) {
      worst = vu;
      p = 2 * j + 1;
    }
  }
  return p;
}

// Dual steps on side p until it is active (full step), a blocking row leaves (partial step, then again),
// or p turns out implied or the problem infeasible; a dual step only (z = 0) when p's normal depends on
// the active ones. Optimal: go on scanning.
Status Solver::addViolated(const Data& data, int p, int& rescues) {
  const int n = n_;
  const double dep_tol = settings_.dependency_tolerance;
  auto x = x_.head(n);
  const int jp = p >> 1;
  const double bp = rhs(data, p);
  u_[q_] = 0.0;
  for (;;) {
    if (++iterations_ > settings_.max_iterations) return Status::IterationLimit;
    computeD(data, p);
    const double d_norm = d_.head(n).norm();
    const double tail = q_ < n ? d_.segment(q_, n - q_).norm() : 0.0;
    const bool dependent = q_ >= n || tail <= dep_tol * d_norm || tail == 0.0;
    if (q_ > 0) {
      r_.head(q_) = d_.head(q_);
      R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solveInPlace(r_.head(q_));
    }
    double t1 = kInf;
    int block = -1;
    for (int k = me_; k < q_; ++k)
      if (r_[k] > 0.0) {
        const double ratio = u_[k] / r_[k];
        if (ratio < t1) {
          t1 = ratio;
          block = k;
        }
      }
    double t2 = kInf;
    if (!dependent) {
      z_.head(n).noalias() = J_.block(0, q_, n, n - q_) * d_.segment(q_, n - q_);
      const double sp = normalDot(data, p, x) - bp;
      t2 = std::max(0.0, -sp / (tail * tail));
    }
    const double t = std::min(t1, t2);
    if (t == kInf) {
      // Dual unbounded: no x meets the active rows and p — unless p's violation is rounding in x,
      // which happens when H is only semi-definite (x = Jy with a large J). The data decide first:
      // p's normal is N r over the active normals, so with the active rows at their sides its value is
      // Σ r_k b_k; if that meets p, p is implied and x's reading is rounding (FOUND 8: an equality's
      // copy with a one-sided row at the same value, read violated by 1e-7 at ‖x‖ = 9). Otherwise
      // polish and look again before concluding; this drops p and restarts from the current active set.
      if (dependent && impliedByActive(data, bp, true)) {
        if (const Status s = startingPair(data); s != Status::Optimal) return s;
        state_[jp] = kImplied;
        return Status::Optimal;
      }
      if (rescues >= 2) return farkasProof(data, p) ? Status::Infeasible : Status::NumericalFailure;
      ++rescues;
      if (const Status s = startingPair(data); s != Status::Optimal) return s;
      refine(data);
      return Status::Optimal;
    }
    if (t2 == kInf) {
      u_.head(q_) -= t * r_.head(q_);
      u_[q_] += t;
      state_[active_[block] >> 1] = kFree;
      removeActive(block);
      continue;
    }
    x += t * z_.head(n);
    u_.head(q_) -= t * r_.head(q_);
    u_[q_] += t;
    if (t2 <= t1) {
      const double up = u_[q_];
      addActive(p);
      u_[q_ - 1] = up;
      state_[jp] = (p & 1) ? kUpperActive : kLowerActive;
      return Status::Optimal;
    }
    state_[active_[block] >> 1] = kFree;
    removeActive(block);
  }
}

void Solver::storeResults(const Data& data) {
  const int n = n_, m = m_;
  x_out_.head(n) = x_.head(n);
  y_out_.head(m).setZero();
  z_out_.head(n).setZero();
  for (int j = 0; j < n + m; ++j) activity_[j < n ? j : n_cap_ + (j - n)] = Activity::Inactive;
  for (int k = 0; k < q_; ++k) {
    const int id = active_[k], j = id >> 1;
    const double multiplier = (id & 1) ? u_[k] : -u_[k];
    const Activity a = state_[j] == kEqualityActive ? Activity::Equality
                       : (id & 1)                   ? Activity::Upper
                                                    : Activity::Lower;
    if (j < n) {
      z_out_[j] = multiplier;
      activity_[j] = a;
    } else {
      y_out_[j - n] = multiplier;
      activity_[n_cap_ + (j - n)] = a;
    }
  }
  auto Hx = work_.head(n);
  multiplyH(data, x_.head(n), Hx);
  Hx -= shift_ * x_.head(n);  // the real H
  objective_ = 0.5 * x_.head(n).dot(Hx) + data.g.dot(x_.head(n));
  n_out_ = n;
  m_out_ = m;
  active_out_ = q_;
}

// The dual ray at a dual-unbounded step, in the caller's terms: p's side with weight 1 and each active side k
// with −r_k (≥ 0 for inequalities: no r_k > 0 blocked the step). Side `id` reads σ aᵀx ≥ σ b, so its weight c
// is a multiplier −σc on row or bound j; then Aᵀy + z = −Σ c·(normal) = −w and the support is −Σ c·b.
// The proof holds when the margin Σ c·b clears the feasibility tolerance and w is rounding of its terms.
bool Solver::farkasProof(const Data& data, int p) {
  const int n = n_;
  farkas_y_.head(m_).setZero();
  farkas_z_.head(n).setZero();
  double margin = 0.0, size = 0.0, terms = 0.0;
  auto add = [&](int id, double c) {
    const int j = id >> 1;
    const double y = (id & 1) ? c : -c;
    const double b = rhs(data, id);
    margin += c * b;
    size = std::max(size, std::abs(c * b));
    if (j < n) {
      farkas_z_[j] += y;
      terms += std::abs(c);
    } else {
      farkas_y_[j - n] += y;
      terms += std::abs(c) * At_.col(j - n).head(n).lpNorm<Eigen::Infinity>();
    }
  };
  add(p, 1.0);
  for (int k = 0; k < q_; ++k) add(active_[k], -r_[k]);
  auto w = work_.head(n);
  w = farkas_z_.head(n);
  if (m_ > 0) w.noalias() += At_.topLeftCorner(n, m_) * farkas_y_.head(m_);
  const double tol = 10.0 * settings_.feasibility_tolerance * std::max(1.0, size);
  certificate_ = margin > tol && w.lpNorm<Eigen::Infinity>() <= settings_.dependency_tolerance * std::max(1.0, terms);
  return certificate_;
}

}  // namespace mot::qp

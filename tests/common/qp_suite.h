#pragma once
// A benchmark of hard dense QPs, in the spirit of the Maros–Meszaros set (which cannot be downloaded here):
// large-norm solutions, LP-like problems with many two-sided rows, semi-definite H, badly scaled data,
// degenerate rows (duplicated, nearly parallel, zero, more active than variables), and infeasible ones.
// Each problem is judged as the qpbenchmark suite judges answers: the real problem's absolute primal
// residual, dual residual and duality gap. The judge shares no code with the solver.
#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "common/qp_reference.h"

namespace mot::testing {

struct SuiteQp {
  std::string family;  ///< large_norm, lp_like, semidefinite, badly_scaled, degenerate, infeasible
  DenseQp qp;
  bool feasible = true;  ///< by construction (infeasible ones are infeasible by construction too)
};

/// `count` problems per family, n in [10, max_n], seeded.
std::vector<SuiteQp> hardQpSuite(unsigned seed, int count, int max_n);

/// qpbenchmark's residuals of (x, y, z) in the convention H x + g + Aᵀy + z = 0 (the real H):
/// primal = the largest absolute violation of a side, dual = ‖Hx + g + Aᵀy + z‖∞,
/// gap = |xᵀHx + gᵀx + Σ_i (uA_i y_i⁺ + lA_i y_i⁻) + Σ_j (u_j z_j⁺ + l_j z_j⁻)| (infinite when a multiplier
/// pushes against a missing side).
struct Residuals {
  double primal = 0, dual = 0, gap = 0;
  bool within(double accuracy) const { return primal <= accuracy && dual <= accuracy && gap <= accuracy; }
};
Residuals judge(const DenseQp& qp, const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& z);

/// An infeasibility certificate (y, z) checked on the data, summed in long double: w = Aᵀy + z (z only with
/// bounds) and the support σ = Σ (yᵢ > 0 ? yᵢ uAᵢ : yᵢ lAᵢ) + Σ (zⱼ > 0 ? zⱼ uⱼ : zⱼ lⱼ) (+inf against a missing
/// side). Since 0 = wᵀx − wᵀx and yᵀAx + zᵀx ≤ σ for every x meeting the sides, any such x has
/// ‖x‖₁ ≥ −σ / ‖w‖∞ (`least_norm`, infinite when w = 0): no x of a smaller norm is feasible.
struct FarkasCheck {
  double residual = 0, support = 0, least_norm = 0;
  bool proves(double min_norm) const { return support < 0 && least_norm >= min_norm; }
};
FarkasCheck farkasCheck(const DenseQp& qp, const Eigen::VectorXd& y, const Eigen::VectorXd& z);

/// A walking MPC QP of the kind of the public robotics sets: a linear inverted pendulum's ZMP (CoM height
/// 0.8 m) kept in a moving support interval, condensed over N steps of 0.1 s with the jerks of both axes as
/// x (n = 2N, 2N rows, H = αI + PzuᵀPzu per axis: definite, of condition ~1e12 for long horizons). `variant`
/// shifts the footsteps; an odd one tracks a reference beyond the supports (many rows active). Feasible in
/// exact arithmetic (Pzu is invertible), though over long horizons only with enormous jerks.
DenseQp walkingMpcQp(int N, int variant, std::mt19937& rng);

}  // namespace mot::testing

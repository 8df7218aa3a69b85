#pragma once
// A hierarchy solved level by level by an independent solver (ALGLIB's minqp, or the KKT system of an
// equality-only level): the reference the iHQP tests and the certificate of saturated states compare with.
#include <Eigen/Core>
#include <vector>

#include "mot/solvers/problem.h"

namespace mot::testing {

/// ½‖A x − b‖²_W + cᵀx of a level.
double taskValue(const mot::solvers::Level& L, const Eigen::VectorXd& x);

/// Level i as its own QP, the higher levels as equalities U x = U x_{i−1}^ref (U an orthonormal basis,
/// from an SVD, of the stacked W^{1/2} A rows above), every constraint of the levels ≤ i, the global ones and
/// the bounds, regularised by ½λ‖x‖². `optima` gets each level's reference optimum, `violations` (if given)
/// each level's largest constraint violation. Returns the level the reference failed at (−1: all solved).
int referenceHierarchy(const mot::solvers::Problem& p, double lambda, std::vector<Eigen::VectorXd>& optima,
                       std::vector<double>* violations = nullptr, bool exact_equalities = false);

/// A certificate of a hierarchy's answer x, level by level, from x itself: with every higher level held at
/// x's values exactly (x + Z y, Z an orthonormal null-space basis of the stacked W^{1/2} A_j, j < i, from an
/// SVD), how much can level i's task value ½‖A_i x − b_i‖²_W + c_iᵀx (no regularisation: the solver's
/// tie-breaker is not the problem) still drop within the constraints? ALGLIB solves that QP in y (with
/// ½·1e-12‖y‖² for conditioning). `improvement[i]` is the drop (≥ 0 up to ALGLIB's accuracy; x is optimal
/// for level i when it is ~0), `step_violation[i]` how far ALGLIB's improving step leaves the constraints;
/// `violation` the largest relative constraint violation of x.
///
/// Exact first-order referee (`kkt_residual`, `exact_improvement`), in long double and without ALGLIB: at
/// y = 0 the sides within 1e-9 (relative) of x are active; a nonnegative least-squares fit (Lawson–Hanson)
/// of their normals to −gradient leaves a residual ρ. ρ = 0 is a KKT certificate (x optimal for the level,
/// up to moving those sides by 1e-9); otherwise d = −ρ keeps every active side and descends, and the
/// largest drop along d within every other side (exact ratio test) is a feasible improvement.
struct Certificate {
  std::vector<double> improvement, value;
  std::vector<double> kkt_residual;       ///< per level: ‖ρ‖ / max(1, ‖gradient‖)
  std::vector<double> exact_improvement;  ///< per level: the drop along d = −ρ, every side kept
  std::vector<double> step_violation, step;  ///< per level: the improving step's largest relative violation, its size
  double violation = 0;
  bool solved = true;  ///< false when ALGLIB failed on some level (inconclusive)
};
Certificate certify(const mot::solvers::Problem& p, const Eigen::VectorXd& x);

}  // namespace mot::testing

#pragma once
// Settings of the dense QP engine (see solver.h for the problem and the method).
namespace mot::qp {

struct Settings {
  /// ε: curvature added to the factored H so that a positive semi-definite H becomes definite (the dual
  /// method needs a Cholesky factor). In least-squares form (H = MᵀM + λI) it is the least curvature: the
  /// factor gets max(λ, ε), so a λ ≥ ε adds nothing. It is not part of the problem: proximal passes remove its bias (see
  /// solver.h). Why 1e-9 and not smaller: with 1e-10, rank-deficient H left cond·eps near 1, and the refined
  /// KKT residual stalled at 1e-6–1e-4 in 2 of 30,000 stress problems; with 1e-9, none in 90,000.
  /// A semi-definite H of large norm whose H + εI does not factor (its zero eigenvalues carry rounding of
  /// n·eps·max H_ii, below −ε) gets a shift grown to a multiple of that rounding; ε = 0 never grows.
  double regularization = 1e-9;
  /// Cap on active-set changes (additions + removals) per solve, proximal passes included; reaching it
  /// returns IterationLimit.
  int max_iterations = 1000;
  /// Cap on proximal passes (re-solves with g − εx from the last answer, see solver.h). A solve that needs
  /// more does not return Optimal; passes that drift without shrinking return Unbounded.
  int max_proximal_passes = 50;
  /// Start from the active set of the previous solve (same n and m), after dropping rows whose
  /// multipliers have the wrong sign at the new data. Off: every solve starts from the
  /// unconstrained minimum.
  bool warm_start = true;
  /// Primal: a side is violated when it is off by more than this times max(1, |bound|).
  double feasibility_tolerance = 1e-9;
  /// Dual: Optimal needs ‖Hx + g + Aᵀy + z‖∞ (the real H, without ε) ≤ this times
  /// max(1, ‖Hx‖∞, ‖g‖∞, max_k |y_k|‖a_k‖∞) (a_k the active normals: large multipliers that cancel in
  /// Aᵀy leave rounding of their own size).
  double optimality_tolerance = 1e-9;
  /// Judge the final check with absolute residuals, as the qpbenchmark suite does: every side within
  /// feasibility_tolerance, the dual residual within optimality_tolerance, and the duality gap
  /// |xᵀHx + gᵀx + Σ support terms| within optimality_tolerance. Off (the default): the scaled tests above.
  bool absolute_tolerances = false;
  /// A new active row whose normal lies in the span of the active normals up to this relative size
  /// (‖J₂ᵀn‖ ≤ tol·‖Jᵀn‖, in the metric of H⁻¹) is treated as linearly dependent.
  double dependency_tolerance = 1e-10;
};

}  // namespace mot::qp

#pragma once
// Settings of the dense QP engine (see solver.h for the problem and the method).
namespace mot::qp {

struct Settings {
  /// ε in H + εI. Added to the diagonal at every solve so that a positive semi-definite H becomes
  /// definite (the dual method needs a Cholesky factor). It perturbs the solution by O(ε‖x‖). Why
  /// 1e-9 and not smaller: with 1e-10, rank-deficient H left cond·eps near 1, and the refined KKT
  /// residual stalled at 1e-6–1e-4 in 2 of 30,000 stress problems; with 1e-9, none in 90,000.
  double regularization = 1e-9;
  /// Cap on active-set changes (additions + removals) per solve; reaching it returns IterationLimit.
  int max_iterations = 1000;
  /// Start from the active set of the previous solve (same n and m), after dropping rows whose
  /// multipliers have the wrong sign at the new data. Off: every solve starts from the
  /// unconstrained minimum.
  bool warm_start = true;
  /// A side is violated when it is off by more than this times max(1, |bound|).
  double feasibility_tolerance = 1e-9;
  /// A new active row whose normal lies in the span of the active normals up to this relative size
  /// (‖J₂ᵀn‖ ≤ tol·‖Jᵀn‖, in the metric of H⁻¹) is treated as linearly dependent.
  double dependency_tolerance = 1e-10;
};

}  // namespace mot::qp

#pragma once
// The solver-level problem: what a stack of tasks and constraints hands to a hierarchical solver each cycle.
//
//   level i:  min_x  ½ ‖A_i x − b_i‖²_{W_i}  (+ c_iᵀ x if c_i is non-empty)
//             s.t.   lC_i ≤ C_i x ≤ uC_i        (local constraints of level i and of every level above)
//                    lC_g ≤ C_g x ≤ uC_g        (global constraints)
//                    l ≤ x ≤ u                  (global bounds)
//                    levels above i kept at their optimum (how: see the solver's header)
//
// Equalities are rows with lower = upper; ±infinity marks a missing side. All sizes are fixed once a
// solver is built for a problem: the stack refills the same matrices every cycle, nothing is resized.
#include <Eigen/Core>
#include <limits>
#include <vector>

#include "mot/common/blocks.h"
#include "mot/qp/status.h"

namespace mot::solvers {

/// Two-sided linear constraints lower ≤ C x ≤ upper (rows may be 0).
struct LinearConstraints {
  Eigen::MatrixXd C;        ///< m x n
  Eigen::VectorXd lower;    ///< m
  Eigen::VectorXd upper;    ///< m

  void resize(int rows, int n) {
    C.setZero(rows, n);
    lower.setConstant(rows, -std::numeric_limits<double>::infinity());
    upper.setConstant(rows, std::numeric_limits<double>::infinity());
  }
  int rows() const { return static_cast<int>(C.rows()); }
};

/// One priority level: a weighted least-squares objective and its local constraints.
struct Level {
  Eigen::MatrixXd A;        ///< r x n
  Eigen::VectorXd b;        ///< r
  Eigen::MatrixXd W;        ///< r x r, symmetric positive semi-definite (identity by default)
  Eigen::VectorXd c;        ///< n, linear term; empty = none
  LinearConstraints constraints;  ///< local to this level (kept by the levels below too)

  void resize(int rows, int n, int constraint_rows = 0) {
    A.setZero(rows, n);
    b.setZero(rows);
    W.setIdentity(rows, rows);
    c.resize(0);
    constraints.resize(constraint_rows, n);
  }
  int rows() const { return static_cast<int>(A.rows()); }
};

/// A whole hierarchy: levels (highest priority first), global constraints and bounds.
struct Problem {
  int n = 0;                        ///< number of variables
  Blocks blocks;                    ///< x's layout: named blocks (mot/stack/layout.h); empty = unnamed
  std::vector<Level> levels;
  LinearConstraints global;         ///< applies at every level
  Eigen::VectorXd lower_bound;      ///< n (−∞ where none); empty = no bounds
  Eigen::VectorXd upper_bound;      ///< n (+∞ where none); empty = no bounds
};

/// What solve() reports (mot/qp/status.h: the QP engine's statuses, one type for every solver). On anything
/// but Optimal the solver's solution is the last good one.
using Status = qp::Status;
using qp::kStatusCount;
using qp::toString;

/// True when `p` has n variables, the layout `blocks`, the given rows per level (A, b, W) and per local constraint block, and
/// `global_rows` global rows: the shape a solver was built for. Linear terms and bounds are the solver's own
/// business (eHQP ignores them).
bool levelShapesMatch(const Problem& p, int n, const Blocks& blocks, const std::vector<int>& level_rows,
                      const std::vector<int>& level_constraint_rows, int global_rows);

}  // namespace mot::solvers

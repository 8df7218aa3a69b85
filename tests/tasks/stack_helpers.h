#pragma once
// Helpers for the task/stack tests: one level of a Problem as a dense QP solved by ALGLIB (independent
// of MoT's solvers), and a weighted least squares solved with Eigen.
#include <Eigen/Dense>

#include <memory>

#include "common/qp_reference.h"
#include "common/test_utils.h"
#include "mot/model/model_interface.h"
#include "mot/solvers/problem.h"

namespace mot::testing {

/// The robots of the task tests: COMAN (floating base, with its SRDF) and Panda.
inline std::shared_ptr<mot::model::ModelInterface> coman() {
  return mot::model::loadModel(modelPath("coman/coman_floating_base.urdf"),
                               mot::testing::loadOptions(true, modelPath("coman/coman_floating_base.srdf")));
}
inline std::shared_ptr<mot::model::ModelInterface> panda() { return mot::model::loadModel(modelPath("panda/panda.urdf")); }

/// The model at q, at rest, updated.
inline void setState(mot::model::ModelInterface& m, const Eigen::VectorXd& q) {
  m.setJointPosition(q);
  m.setJointVelocity(Eigen::VectorXd::Zero(m.nv()));
  m.update();
}

/// min ½‖A_i x − b_i‖²_W + c_iᵀx + ½ε‖x‖² s.t. level i's local constraints (and, if `above`, those of the levels
/// above), the global constraints and bounds. Throws if ALGLIB fails.
inline Eigen::VectorXd solveLevel(const mot::solvers::Problem& p, int i, bool above = true, double eps = 1e-10) {
  const auto& L = p.levels[static_cast<std::size_t>(i)];
  DenseQp qp;
  qp.H = L.A.transpose() * L.W * L.A + eps * Eigen::MatrixXd::Identity(p.n, p.n);
  qp.g = -L.A.transpose() * L.W * L.b;
  if (L.c.size() > 0) qp.g += L.c;
  int rows = p.global.rows();
  for (int j = above ? 0 : i; j <= i; ++j) rows += p.levels[static_cast<std::size_t>(j)].constraints.rows();
  qp.A.setZero(rows, p.n);
  qp.lA.setZero(rows);
  qp.uA.setZero(rows);
  int r = 0;
  auto add = [&](const mot::solvers::LinearConstraints& c) {
    qp.A.middleRows(r, c.rows()) = c.C;
    qp.lA.segment(r, c.rows()) = c.lower;
    qp.uA.segment(r, c.rows()) = c.upper;
    r += c.rows();
  };
  add(p.global);
  for (int j = above ? 0 : i; j <= i; ++j) add(p.levels[static_cast<std::size_t>(j)].constraints);
  qp.l = p.lower_bound;
  qp.u = p.upper_bound;
  Eigen::VectorXd x;
  if (!alglibSolve(qp, x)) throw std::runtime_error("ALGLIB failed");
  return x;
}

/// argmin ½‖A x − b‖²_W (full column rank assumed).
inline Eigen::VectorXd weightedLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::MatrixXd& W) {
  return (A.transpose() * W * A).ldlt().solve(A.transpose() * W * b);
}

}  // namespace mot::testing

#pragma once
// Private to src/solvers: Z ← the columns rank… of Z·Q̂, the basis of the freedom left once a level is
// frozen (Q̂ from the QR of the level's Mᵀ). Three ways to the same basis, by cost: with Z = I it is
// Q̂'s trailing columns; otherwise the reflectors applied to all of Z, or the trailing columns first
// and then one product. Zs and N are workspaces the size of Z; Z and Zs are swapped (no copy).
#include <Eigen/Core>

#include "mot/qp/pivoted_qr.h"

namespace mot::solvers::detail {

/// Z's first k columns are the basis (identity: Z = I, not stored); returns the new k = k − rank.
inline int freezeLevel(const qp::PivotedQr& qr, int rank, int k, bool identity, Eigen::MatrixXd& Z, Eigen::MatrixXd& Zs,
                       Eigen::MatrixXd& N, Eigen::VectorXd& work) {
  const int n = static_cast<int>(Z.rows()), left = k - rank;
  if (identity) {
    qr.trailingColumns(rank, Z.topLeftCorner(n, left));
  } else if (qr.trailingColumnsCost(rank) + double(n) * k * left < qr.applyOnTheRightCost(n)) {
    auto basis = N.topLeftCorner(k, left);
    qr.trailingColumns(rank, basis);
    Zs.leftCols(left).noalias() = Z.leftCols(k) * basis;
    Z.swap(Zs);
  } else {
    qr.applyQOnTheRight(Z.leftCols(k), Zs.leftCols(k), work);
    Z.swap(Zs);
    for (int c = 0; c < left; ++c) Z.col(c) = Z.col(c + rank);
  }
  return left;
}

}  // namespace mot::solvers::detail

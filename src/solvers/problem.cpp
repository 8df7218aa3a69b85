#include "mot/solvers/problem.h"

namespace mot::solvers {

bool levelShapesMatch(const Problem& p, int n, const Blocks& blocks, const std::vector<int>& level_rows,
                      const std::vector<int>& level_constraint_rows, int global_rows) {
  if (p.n != n || p.levels.size() != level_rows.size()) return false;
  if (!sameBlocks(p.blocks, blocks)) return false;  // same sizes, another layout: not the problem it was built for
  auto constraintsMatch = [&](const LinearConstraints& c, int rows) {
    return c.rows() == rows && (rows == 0 || c.C.cols() == n) && c.lower.size() == rows && c.upper.size() == rows;
  };
  if (!constraintsMatch(p.global, global_rows)) return false;
  for (std::size_t i = 0; i < p.levels.size(); ++i) {
    const Level& L = p.levels[i];
    const int r = level_rows[i];
    if (L.rows() != r || (r > 0 && L.A.cols() != n) || L.b.size() != r || L.W.rows() != r || L.W.cols() != r)
      return false;
    if (!constraintsMatch(L.constraints, level_constraint_rows[i])) return false;
  }
  return true;
}

}  // namespace mot::solvers

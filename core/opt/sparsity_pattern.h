// The structure of a sparse Jacobian (pagmo's sparsity patterns): which entries may be nonzero.
// A problem states it once; each evaluation then fills the values of those entries only.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace suspopt {

// Entry k is (rows[k], cols[k]) of a row_count × col_count matrix. Sorted by row, then column,
// without repeats: the order of the values every evaluation fills.
struct SparsityPattern {
  int row_count = 0;
  int col_count = 0;
  std::vector<int> rows = {};
  std::vector<int> cols = {};

  std::size_t nonzeros() const { return rows.size(); }
  // Where each row's entries start: row i's are [starts[i], starts[i + 1]), row_count + 1 offsets.
  std::vector<std::size_t> RowStarts() const;
  // out += Jᵀ r for the matrix J of these entries with `values` (col_count entries of `out`,
  // row_count of `r`): the gradient of ½‖r‖².
  void AddTransposeTimes(const double* values, const double* r, double* out) const;
  // Why the pattern is not one of a row_count × col_count matrix as above (sizes that disagree,
  // an index out of range, entries out of order or repeated); empty when it is.
  std::string Problem(int expected_rows, int expected_cols) const;
  // As Problem, for the lower triangle of an n × n matrix (a Hessian's): also every entry's row ≥
  // its column.
  std::string LowerTriangleProblem(int n) const;
};

}  // namespace suspopt

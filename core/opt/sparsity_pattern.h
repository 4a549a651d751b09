// The structure of a sparse Jacobian (pagmo's sparsity patterns): which entries may be nonzero.
// A problem states it once; each evaluation then fills the values of those entries only.
#pragma once

#include <cstddef>
#include <stdexcept>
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

// The lower triangle of Σ_g x_g x_gᵀ for groups of columns of an n × n matrix, each x_g nonzero on
// its group only: the Gauss–Newton Hessian JᵀJ (a group per residual, its Jacobian's columns) and
// a sum of elements' Hessians (a group per element, its variables). Group g holds the ascending
// columns cols[starts[g]] … cols[starts[g + 1] − 1]. `pattern` holds the entries, sorted and
// unique; a group's pairs (a, b) with b ≤ a, taken group by group, a then b ascending, are the
// pairs p = 0, 1, …, and pair p adds to entry entry_of_pair[p].
struct GroupPairs {
  SparsityPattern pattern;
  std::vector<std::size_t> entry_of_pair;
};
GroupPairs LowerTriangleOfGroups(int n, const std::vector<int>& cols,
                                 const std::vector<std::size_t>& starts);

// For the element-wise automatic differentiation: throws std::invalid_argument ("NAME: WHAT I has
// K variables, more than MAX", "NAME: WHAT I's variables are not ascending parameters") unless
// `variables` are at most `max` ascending indices in [0, n). WHAT: "residual", "element".
void CheckVariables(const std::string& name, const char* what, int index,
                    const std::vector<int>& variables, int max, int n);

}  // namespace suspopt

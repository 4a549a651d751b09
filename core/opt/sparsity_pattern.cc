#include "core/opt/sparsity_pattern.h"

namespace suspopt {

std::vector<std::size_t> SparsityPattern::RowStarts() const {
  std::vector<std::size_t> starts(static_cast<std::size_t>(row_count) + 1, 0);
  for (const int row : rows) ++starts[static_cast<std::size_t>(row) + 1];
  for (std::size_t i = 1; i < starts.size(); ++i) starts[i] += starts[i - 1];
  return starts;
}

void SparsityPattern::AddTransposeTimes(const double* values, const double* r, double* out) const {
  for (std::size_t k = 0; k < rows.size(); ++k) out[cols[k]] += values[k] * r[rows[k]];
}

std::string SparsityPattern::Problem(int expected_rows, int expected_cols) const {
  if (row_count != expected_rows || col_count != expected_cols) {
    return "the sparsity pattern is " + std::to_string(row_count) + " × " +
           std::to_string(col_count) + ", the problem's Jacobian " + std::to_string(expected_rows) +
           " × " + std::to_string(expected_cols);
  }
  if (rows.size() != cols.size()) return "the sparsity pattern's rows and columns differ in count";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < 0 || rows[k] >= row_count || cols[k] < 0 || cols[k] >= col_count) {
      return "the sparsity pattern's entry " + std::to_string(k) + " lies outside the matrix";
    }
    if (k > 0 && (rows[k] < rows[k - 1] || (rows[k] == rows[k - 1] && cols[k] <= cols[k - 1]))) {
      return "the sparsity pattern's entry " + std::to_string(k) +
             " is out of order or repeated (sorted by row, then column)";
    }
  }
  return {};
}

std::string SparsityPattern::LowerTriangleProblem(int n) const {
  if (std::string why = Problem(n, n); !why.empty()) return why;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] < cols[k]) {
      return "the sparsity pattern's entry " + std::to_string(k) +
             " lies above the diagonal (a Hessian's pattern is its lower triangle)";
    }
  }
  return {};
}

}  // namespace suspopt

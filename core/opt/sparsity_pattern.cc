#include "core/opt/sparsity_pattern.h"

#include <algorithm>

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

GroupPairs LowerTriangleOfGroups(int n, const std::vector<int>& cols,
                                 const std::vector<std::size_t>& starts) {
  struct Term {
    int row, col;
    std::size_t pair;
  };
  std::vector<Term> terms;
  for (std::size_t g = 0; g + 1 < starts.size(); ++g) {
    for (std::size_t a = starts[g]; a < starts[g + 1]; ++a) {
      for (std::size_t b = starts[g]; b <= a; ++b) {
        terms.push_back({cols[a], cols[b], terms.size()});  // ascending columns: cols[a] ≥ cols[b]
      }
    }
  }
  std::sort(terms.begin(), terms.end(), [](const Term& x, const Term& y) {
    return x.row != y.row ? x.row < y.row : x.col < y.col;
  });
  GroupPairs result{.pattern = {.row_count = n, .col_count = n},
                    .entry_of_pair = std::vector<std::size_t>(terms.size())};
  SparsityPattern& p = result.pattern;
  for (const Term& t : terms) {
    if (p.rows.empty() || p.rows.back() != t.row || p.cols.back() != t.col) {
      p.rows.push_back(t.row);
      p.cols.push_back(t.col);
    }
    result.entry_of_pair[t.pair] = p.rows.size() - 1;
  }
  return result;
}

void CheckVariables(const std::string& name, const char* what, int index,
                    const std::vector<int>& variables, int max, int n) {
  const std::string which = name + ": " + what + " " + std::to_string(index);
  if (static_cast<int>(variables.size()) > max) {
    throw std::invalid_argument(which + " has " + std::to_string(variables.size()) +
                                " variables, more than " + std::to_string(max));
  }
  for (std::size_t k = 0; k < variables.size(); ++k) {
    if (variables[k] < 0 || variables[k] >= n || (k > 0 && variables[k] <= variables[k - 1])) {
      throw std::invalid_argument(which + "'s variables are not ascending parameters");
    }
  }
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

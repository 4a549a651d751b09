// Sparse least squares from elements, differentiated exactly: residual i is a function of a few
// of the parameters (its element's variables), templated on its scalar type, and the problem's
// sparse Jacobian comes from one forward-mode automatic differentiation (Ceres' Jet) per element.
// What the scalable test problems are made of (problems/testsets/large_problems.h), and what a
// user writes for a problem of 10⁵ unknowns with a few per residual.
//
// The element functor F has
//   static constexpr int kMaxVariables                       (> 0) variables of any element
//   int parameter_count() const, int residual_count() const
//   void Variables(int i, std::vector<int>* variables) const   residual i's, ascending
//   template <class T> T Residual(int i, const T* v) const    v: those variables, in that order
//   Eigen::VectorXd start() const
// Everything is const, so the problem may be evaluated from several threads at once. The
// structure is read once, when the problem is made; an evaluation allocates nothing.
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/opt/problem.h"

namespace suspopt {

template <class F>
class SparseAutoDiffProblem final : public Problem {
 public:
  static constexpr int kK = F::kMaxVariables;
  static_assert(kK > 0, "an element has at least one variable");

  // Throws std::invalid_argument when an element has more than kMaxVariables variables or they
  // are not ascending within [0, parameter_count()).
  SparseAutoDiffProblem(std::string name, F functor)
      : name_(std::move(name)), functor_(std::move(functor)) {
    const int m = functor_.residual_count();
    const int n = functor_.parameter_count();
    pattern_ = {.row_count = m, .col_count = n};
    std::vector<int> variables;
    for (int i = 0; i < m; ++i) {
      variables.clear();
      functor_.Variables(i, &variables);
      CheckVariables(name_, "residual", i, variables, kK, n);
      for (const int v : variables) {
        pattern_.rows.push_back(i);
        pattern_.cols.push_back(v);
      }
    }
    row_start_ = pattern_.RowStarts();
  }

  std::string name() const override { return name_; }
  int parameter_count() const override { return pattern_.col_count; }
  int residual_count() const override { return pattern_.row_count; }
  Eigen::VectorXd start() const override { return functor_.start(); }
  bool has_derivatives() const override { return true; }
  const SparsityPattern* residual_sparsity() const override { return &pattern_; }

  bool SparseResiduals(const double* x, double* residuals, double* values) const override {
    using Jet = ceres::Jet<double, kK>;
    std::array<double, kK> plain{};
    std::array<Jet, kK> jets{};
    for (int i = 0; i < pattern_.row_count; ++i) {
      const std::size_t first = row_start_[static_cast<std::size_t>(i)];
      const int count = static_cast<int>(row_start_[static_cast<std::size_t>(i) + 1] - first);
      if (values == nullptr) {
        for (int k = 0; k < count; ++k) plain[k] = x[pattern_.cols[first + k]];
        residuals[i] = functor_.template Residual<double>(i, plain.data());
      } else {
        for (int k = 0; k < count; ++k) jets[k] = Jet(x[pattern_.cols[first + k]], k);
        const Jet r = functor_.template Residual<Jet>(i, jets.data());
        residuals[i] = r.a;
        for (int k = 0; k < count; ++k) values[first + k] = r.v[k];
      }
      if (!std::isfinite(residuals[i])) return false;
    }
    return true;
  }

  // The dense form (for solvers without sparse derivatives), the sparse values scattered.
  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    if (jacobian == nullptr) return SparseResiduals(x, residuals, nullptr);
    std::vector<double> values(pattern_.nonzeros());
    if (!SparseResiduals(x, residuals, values.data())) return false;
    const long n = pattern_.col_count;
    std::fill(jacobian, jacobian + static_cast<long>(pattern_.row_count) * n, 0.0);
    for (std::size_t k = 0; k < values.size(); ++k) {
      jacobian[pattern_.rows[k] * n + pattern_.cols[k]] = values[k];
    }
    return true;
  }

  const F& functor() const { return functor_; }

 private:
  std::string name_;
  F functor_;
  SparsityPattern pattern_;
  std::vector<std::size_t> row_start_;  // row i's entries: [row_start_[i], row_start_[i + 1])
};

}  // namespace suspopt

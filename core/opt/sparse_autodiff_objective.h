// A scalar objective that is a sum of elements, differentiated exactly: f(x) = Σ_e f_e(x_{V(e)}),
// each element a templated function of a few of the parameters (its variables), with the
// gradient from one forward-mode pass per element (Ceres' Jet) and the sparse Hessian from one
// forward-over-forward pass (a Jet of Jets). What the minimal surface of the `large` suite is
// made of (problems/testsets/large_problems.h), and what a user writes for a scalar objective of
// 10⁵ unknowns with a few per element: the solvers that use hessian_sparsity() (ipopt) then hold
// O(n) numbers, not n².
//
// The element functor F has
//   static constexpr int kMaxVariables                       (> 0) variables of any element
//   int parameter_count() const, int element_count() const
//   void Variables(int e, std::vector<int>* variables) const   element e's, ascending (maybe none)
//   template <class T> T Element(int e, const T* v) const      v: those variables, in that order;
//                                                              constants as Constant<T>(c)
//   Eigen::VectorXd start() const
// and optionally (detected at compile time) Eigen::VectorXd lower_bounds() const and
// upper_bounds() const. Everything is const, so the problem may be evaluated from several threads
// at once. The structure is read once, when the problem is made; an evaluation allocates nothing.
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/opt/problem.h"
#include "core/opt/sparsity_pattern.h"

namespace suspopt {

// The constant c in any scalar type an element is evaluated in: double, a Jet, or a Jet of Jets
// (which, unlike the first two, has no constructor from a double).
template <class T>
T Constant(double c) {
  if constexpr (std::is_same_v<T, double>) {
    return c;
  } else {
    return T(Constant<decltype(T::a)>(c));
  }
}

template <class F>
class SparseAutoDiffObjective final : public Problem {
 public:
  static constexpr int kK = F::kMaxVariables;
  static_assert(kK > 0, "an element has at least one variable");

  // Throws std::invalid_argument when an element has more than kMaxVariables variables or they
  // are not ascending within [0, parameter_count()).
  SparseAutoDiffObjective(std::string name, F functor)
      : name_(std::move(name)), functor_(std::move(functor)) {
    const int n = functor_.parameter_count();
    const int elements = functor_.element_count();
    starts_.push_back(0);
    std::vector<int> v;
    for (int e = 0; e < elements; ++e) {
      v.clear();
      functor_.Variables(e, &v);
      CheckVariables(name_, "element", e, v, kK, n);
      variables_.insert(variables_.end(), v.begin(), v.end());
      starts_.push_back(variables_.size());
    }
    GroupPairs pairs = LowerTriangleOfGroups(n, variables_, starts_);
    hessian_ = std::move(pairs.pattern);
    entry_of_pair_ = std::move(pairs.entry_of_pair);
  }

  std::string name() const override { return name_; }
  int parameter_count() const override { return hessian_.col_count; }
  Eigen::VectorXd start() const override { return functor_.start(); }
  bool has_derivatives() const override { return true; }
  bool has_hessian() const override { return true; }
  const SparsityPattern* hessian_sparsity() const override { return &hessian_; }

  Eigen::VectorXd lower_bounds() const override {
    if constexpr (requires(const F& f) { f.lower_bounds(); }) {
      return functor_.lower_bounds();
    } else {
      return Problem::lower_bounds();
    }
  }
  Eigen::VectorXd upper_bounds() const override {
    if constexpr (requires(const F& f) { f.upper_bounds(); }) {
      return functor_.upper_bounds();
    } else {
      return Problem::upper_bounds();
    }
  }

  bool Objective(const double* x, double* value, double* gradient) const override {
    using Jet = ceres::Jet<double, kK>;
    const int n = parameter_count();
    if (gradient != nullptr) std::fill(gradient, gradient + n, 0.0);
    double sum = 0.0;
    std::array<double, kK> plain{};
    std::array<Jet, kK> jets{};
    for (std::size_t e = 0; e + 1 < starts_.size(); ++e) {
      const std::size_t first = starts_[e];
      const int count = static_cast<int>(starts_[e + 1] - first);
      const int element = static_cast<int>(e);
      if (gradient == nullptr) {
        for (int k = 0; k < count; ++k) plain[k] = x[variables_[first + k]];
        sum += functor_.template Element<double>(element, plain.data());
        continue;
      }
      for (int k = 0; k < count; ++k) jets[k] = Jet(x[variables_[first + k]], k);
      const Jet f = functor_.template Element<Jet>(element, jets.data());
      sum += f.a;
      for (int k = 0; k < count; ++k) gradient[variables_[first + k]] += f.v[k];
    }
    *value = sum;
    return std::isfinite(sum);
  }

  // objective_factor ∇²f (no constraints: the multipliers are not read), the pattern's values.
  bool SparseLagrangianHessian(const double* x, double objective_factor, const double* /*m*/,
                               double* values) const override {
    using Inner = ceres::Jet<double, kK>;
    using Outer = ceres::Jet<Inner, kK>;
    std::fill(values, values + hessian_.nonzeros(), 0.0);
    std::array<Outer, kK> jets{};
    std::size_t pair = 0;
    for (std::size_t e = 0; e + 1 < starts_.size(); ++e) {
      const std::size_t first = starts_[e];
      const int count = static_cast<int>(starts_[e + 1] - first);
      for (int k = 0; k < count; ++k) {
        jets[k] = Outer(Inner(x[variables_[first + k]], k), k);
      }
      const Outer f = functor_.template Element<Outer>(static_cast<int>(e), jets.data());
      for (int a = 0; a < count; ++a) {
        for (int b = 0; b <= a; ++b, ++pair) {
          values[entry_of_pair_[pair]] += objective_factor * f.v[a].v[b];
        }
      }
    }
    return std::all_of(values, values + hessian_.nonzeros(),
                       [](double h) { return std::isfinite(h); });
  }

  // The dense form (for small n), both triangles.
  bool LagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                         double* hessian) const override {
    std::vector<double> values(hessian_.nonzeros());
    if (!SparseLagrangianHessian(x, objective_factor, multipliers, values.data())) return false;
    const std::size_t n = static_cast<std::size_t>(parameter_count());
    std::fill(hessian, hessian + n * n, 0.0);
    for (std::size_t k = 0; k < values.size(); ++k) {
      const auto i = static_cast<std::size_t>(hessian_.rows[k]);
      const auto j = static_cast<std::size_t>(hessian_.cols[k]);
      hessian[i * n + j] = values[k];
      hessian[j * n + i] = values[k];
    }
    return true;
  }

  const F& functor() const { return functor_; }

 private:
  std::string name_;
  F functor_;
  std::vector<int> variables_;       // every element's, concatenated
  std::vector<std::size_t> starts_;  // element e's: [starts_[e], starts_[e + 1]) of variables_
  SparsityPattern hessian_;
  std::vector<std::size_t> entry_of_pair_;  // per element pair (a ≥ b), in order: its entry
};

}  // namespace suspopt

// Problems from functors, with derivatives a user does not write: AutoDiffProblem differentiates a
// functor templated on its scalar type exactly, by forward-mode automatic differentiation (Ceres'
// Jet, as ceres::AutoDiffCostFunction does for a cost); NumericDiffProblem differentiates a
// functor of doubles by central differences (Eigen's NumericalDiff) where templating is not an
// option. Both check the functor's shape at compile time (pagmo's detection of a problem's
// methods): a functor lacking the required members does not compile, with a message saying what
// is missing, and the optional ones are used when present.
//
// The functor, with kParameters (> 0) and either
//   least squares: kResiduals (> 0) and   template <class T> bool operator()(const T* x, T* r)
//   const a scalar:                             template <class T> bool Objective(const T* x, T* f)
//   const
// and optionally
//   bounds:        Eigen::VectorXd lower_bounds() const, upper_bounds() const (kParameters each)
//   constraints:   kConstraints (> 0), template <class T> bool Constraints(const T* x, T* c) const,
//                  Eigen::VectorXd constraint_lower() const, constraint_upper() const.
// For NumericDiffProblem the members take doubles only (no template). A member returns false
// outside the problem's domain. The functor is copied into the problem; its members are const, so
// the problem may be evaluated from several threads at once.
//
// Ceres' jet.h is header-only: this needs the Ceres headers, not the Ceres library.
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/NumericalDiff>
#include <utility>

#include "core/opt/problem.h"

namespace suspopt {

template <class F>
concept HasParameters = requires {
  { F::kParameters } -> std::convertible_to<int>;
}
&&(F::kParameters > 0);

template <class F, class T>
concept ResidualFunctorOf = HasParameters<F> && requires(const F& f, const T* x, T* r) {
  { F::kResiduals } -> std::convertible_to<int>;
  { f(x, r) } -> std::convertible_to<bool>;
} &&(F::kResiduals > 0);

template <class F, class T>
concept ObjectiveFunctorOf = HasParameters<F> && requires(const F& f, const T* x, T* value) {
  { f.Objective(x, value) } -> std::convertible_to<bool>;
};

template <class F>
concept BoundedFunctor = requires(const F& f) {
  { f.lower_bounds() } -> std::convertible_to<Eigen::VectorXd>;
  { f.upper_bounds() } -> std::convertible_to<Eigen::VectorXd>;
};

template <class F, class T>
concept ConstrainedFunctorOf = requires(const F& f, const T* x, T* c) {
  { F::kConstraints } -> std::convertible_to<int>;
  { f.Constraints(x, c) } -> std::convertible_to<bool>;
  { f.constraint_lower() } -> std::convertible_to<Eigen::VectorXd>;
  { f.constraint_upper() } -> std::convertible_to<Eigen::VectorXd>;
}
&&(F::kConstraints > 0);

namespace internal {

// What AutoDiffProblem and NumericDiffProblem share: the functor, the name, the start, and the
// members that need no derivatives.
template <class F>
class FunctorProblem : public Problem {
 public:
  static constexpr int kN = F::kParameters;

  // Throws std::invalid_argument when `start` (or the functor's bounds) has other than
  // kParameters entries.
  FunctorProblem(std::string name, Eigen::VectorXd start, F functor = F{})
      : functor_(std::move(functor)), name_(std::move(name)), start_(std::move(start)) {
    if (start_.size() != kN) Refuse("the start", start_.size());
    if constexpr (BoundedFunctor<F>) {
      const Eigen::Index lower = functor_.lower_bounds().size();
      const Eigen::Index upper = functor_.upper_bounds().size();
      if (lower != kN) Refuse("lower_bounds()", lower);
      if (upper != kN) Refuse("upper_bounds()", upper);
    }
  }

  static constexpr bool kLeastSquares = ResidualFunctorOf<F, double>;
  static constexpr bool kConstrained = ConstrainedFunctorOf<F, double>;

  std::string name() const override { return name_; }
  int parameter_count() const override { return kN; }
  int residual_count() const override {
    if constexpr (kLeastSquares) return F::kResiduals;
    return 0;
  }
  int constraint_count() const override {
    if constexpr (kConstrained) return F::kConstraints;
    return 0;
  }
  Eigen::VectorXd constraint_lower() const override {
    if constexpr (kConstrained) return functor_.constraint_lower();
    return {};
  }
  Eigen::VectorXd constraint_upper() const override {
    if constexpr (kConstrained) return functor_.constraint_upper();
    return {};
  }
  Eigen::VectorXd start() const override { return start_; }
  bool has_derivatives() const override { return true; }
  Eigen::VectorXd lower_bounds() const override {
    if constexpr (BoundedFunctor<F>) return functor_.lower_bounds();
    return Problem::lower_bounds();
  }
  Eigen::VectorXd upper_bounds() const override {
    if constexpr (BoundedFunctor<F>) return functor_.upper_bounds();
    return Problem::upper_bounds();
  }
  const F& functor() const { return functor_; }

 protected:
  F functor_;

 private:
  void Refuse(const char* what, Eigen::Index size) const {
    throw std::invalid_argument(name_ + ": " + what + " has " + std::to_string(size) +
                                " entries, the functor's kParameters is " + std::to_string(kN));
  }
  std::string name_;
  Eigen::VectorXd start_;
};

// y = f(x) and its row-major Jacobian (rows × kN) by one evaluation with Jets.
template <int kN, int kRows, class Call>
bool JetEvaluation(const double* x, double* values, double* jacobian, const Call& call) {
  using Jet = ceres::Jet<double, kN>;
  std::array<Jet, kN> xj;
  for (int j = 0; j < kN; ++j) xj[static_cast<std::size_t>(j)] = Jet(x[j], j);
  std::array<Jet, kRows> yj;
  if (!call(xj.data(), yj.data())) return false;
  for (int i = 0; i < kRows; ++i) {
    const Jet& y = yj[static_cast<std::size_t>(i)];
    values[i] = y.a;
    for (int j = 0; j < kN; ++j) jacobian[i * kN + j] = y.v(j);
  }
  return true;
}

}  // namespace internal

template <class F>
class AutoDiffProblem final : public internal::FunctorProblem<F> {
  using Base = internal::FunctorProblem<F>;
  using Jet = ceres::Jet<double, F::kParameters>;
  static constexpr bool kLeastSquares = ResidualFunctorOf<F, double> && ResidualFunctorOf<F, Jet>;
  static constexpr bool kScalar = ObjectiveFunctorOf<F, double> && ObjectiveFunctorOf<F, Jet>;
  static constexpr bool kConstrained =
      ConstrainedFunctorOf<F, double> && ConstrainedFunctorOf<F, Jet>;
  static_assert(HasParameters<F>, "AutoDiffProblem: the functor needs kParameters > 0");
  static_assert(kLeastSquares || kScalar,
                "AutoDiffProblem: the functor needs kResiduals > 0 with a templated "
                "bool operator()(const T* x, T* residuals) const, or a templated "
                "bool Objective(const T* x, T* value) const");

 public:
  using Base::Base;
  using Base::kN;

  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    if constexpr (kLeastSquares) {
      if (jacobian == nullptr) return this->functor_(x, residuals);
      return internal::JetEvaluation<kN, F::kResiduals>(
          x, residuals, jacobian, [&](const Jet* xj, Jet* rj) { return this->functor_(xj, rj); });
    }
    return Problem::Residuals(x, residuals, jacobian);
  }
  bool Objective(const double* x, double* value, double* gradient) const override {
    if constexpr (kScalar) {
      if (gradient == nullptr) return this->functor_.Objective(x, value);
      return internal::JetEvaluation<kN, 1>(x, value, gradient, [&](const Jet* xj, Jet* fj) {
        return this->functor_.Objective(xj, fj);
      });
    }
    return Problem::Objective(x, value, gradient);
  }
  bool Constraints(const double* x, double* values, double* jacobian) const override {
    if constexpr (kConstrained) {
      if (jacobian == nullptr) return this->functor_.Constraints(x, values);
      return internal::JetEvaluation<kN, F::kConstraints>(
          x, values, jacobian,
          [&](const Jet* xj, Jet* cj) { return this->functor_.Constraints(xj, cj); });
    }
    return Problem::Constraints(x, values, jacobian);
  }
};

// Central differences with Eigen's step, h = ε^(1/3) max(|x_j|, 1)-ish (NumericalDiff's epsfcn
// set so that h balances truncation and rounding for a central difference): about 10 correct
// digits on a smooth function, where automatic differentiation gives all of them.
template <class F>
class NumericDiffProblem final : public internal::FunctorProblem<F> {
  using Base = internal::FunctorProblem<F>;
  static constexpr bool kLeastSquares = Base::kLeastSquares;
  static constexpr bool kScalar = ObjectiveFunctorOf<F, double>;
  static constexpr bool kConstrained = Base::kConstrained;
  static_assert(HasParameters<F>, "NumericDiffProblem: the functor needs kParameters > 0");
  static_assert(kLeastSquares || kScalar,
                "NumericDiffProblem: the functor needs kResiduals > 0 with "
                "bool operator()(const double* x, double* residuals) const, or "
                "bool Objective(const double* x, double* value) const");

 public:
  using Base::Base;
  using Base::kN;

  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    if constexpr (kLeastSquares) {
      return Differentiated<F::kResiduals>(
          x, residuals, jacobian, [&](const double* p, double* r) { return this->functor_(p, r); });
    }
    return Problem::Residuals(x, residuals, jacobian);
  }
  bool Objective(const double* x, double* value, double* gradient) const override {
    if constexpr (kScalar) {
      return Differentiated<1>(x, value, gradient, [&](const double* p, double* f) {
        return this->functor_.Objective(p, f);
      });
    }
    return Problem::Objective(x, value, gradient);
  }
  bool Constraints(const double* x, double* values, double* jacobian) const override {
    if constexpr (kConstrained) {
      return Differentiated<F::kConstraints>(x, values, jacobian, [&](const double* p, double* c) {
        return this->functor_.Constraints(p, c);
      });
    }
    return Problem::Constraints(x, values, jacobian);
  }

 private:
  // The functor in the shape NumericalDiff differentiates; a failed call at any of the
  // differencing points fails the evaluation.
  template <int kRows, class Call>
  struct Differencing {
    using Scalar = double;
    using InputType = Eigen::Matrix<double, kN, 1>;
    using ValueType = Eigen::Matrix<double, kRows, 1>;
    using JacobianType = Eigen::Matrix<double, kRows, kN>;
    enum { InputsAtCompileTime = kN, ValuesAtCompileTime = kRows };
    const Call* call;
    bool* failed;
    int inputs() const { return kN; }
    int values() const { return kRows; }
    int operator()(const InputType& x, ValueType& y) const {
      if (!(*call)(x.data(), y.data())) *failed = true;
      return 0;
    }
  };

  template <int kRows, class Call>
  static bool Differentiated(const double* x, double* values, double* jacobian, const Call& call) {
    if (!call(x, values)) return false;
    if (jacobian == nullptr) return true;
    bool failed = false;
    const Differencing<kRows, Call> functor{&call, &failed};
    // epsfcn: NumericalDiff steps by sqrt(epsfcn) |x_j| (sqrt(epsfcn) where x_j = 0).
    const double cube_root_epsilon = std::cbrt(std::numeric_limits<double>::epsilon());
    Eigen::NumericalDiff<Differencing<kRows, Call>, Eigen::Central> differences(
        functor, cube_root_epsilon * cube_root_epsilon);
    typename Differencing<kRows, Call>::JacobianType jac;
    differences.df(Eigen::Map<const typename Differencing<kRows, Call>::InputType>(x), jac);
    if (failed) return false;
    using RowMajorJacobian =
        Eigen::Matrix<double, kRows, kN, (kN == 1 ? Eigen::ColMajor : Eigen::RowMajor)>;
    Eigen::Map<RowMajorJacobian> out(jacobian);
    out = jac;
    return true;
  }
};

}  // namespace suspopt

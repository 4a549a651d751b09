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
// A size known only at run time (a curve fit's data read from a file) is kDynamic, as Ceres'
// DYNAMIC, and the functor gives it: int parameter_count() const, int residual_count() const,
// int constraint_count() const (each ≥ 1). With fixed kParameters the derivatives take one pass
// of Jets of that size whatever the residuals' count; with dynamic kParameters, one pass per
// kJetStride parameters (Ceres' DynamicAutoDiffCostFunction does the same).
// For NumericDiffProblem the members take doubles only (no template). A member returns false
// outside the problem's domain. The functor is copied into the problem; its members are const, so
// the problem may be evaluated from several threads at once.
//
// Ceres' jet.h is header-only: this needs the Ceres headers, not the Ceres library.
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/NumericalDiff>
#include <utility>
#include <vector>

#include "core/opt/problem.h"

namespace suspopt {

// A functor's size given at run time by its parameter_count(), residual_count() or
// constraint_count() (Ceres' DYNAMIC).
inline constexpr int kDynamic = -1;
// The partial derivatives one pass of a dynamic-size evaluation carries.
inline constexpr int kJetStride = 8;

template <class F>
concept HasParameters = requires {
  { F::kParameters } -> std::convertible_to<int>;
}
&&((F::kParameters > 0) || (F::kParameters == kDynamic && requires(const F& f) {
     { f.parameter_count() } -> std::convertible_to<int>;
   }));

template <class F, class T>
concept ResidualFunctorOf = HasParameters<F> && requires(const F& f, const T* x, T* r) {
  { F::kResiduals } -> std::convertible_to<int>;
  { f(x, r) } -> std::convertible_to<bool>;
} &&((F::kResiduals > 0) || (F::kResiduals == kDynamic && requires(const F& f) {
       { f.residual_count() } -> std::convertible_to<int>;
     }));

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
&&((F::kConstraints > 0) || (F::kConstraints == kDynamic && requires(const F& f) {
     { f.constraint_count() } -> std::convertible_to<int>;
   }));

namespace internal {

// What AutoDiffProblem and NumericDiffProblem share: the functor, the name, the start, the sizes
// (fixed or read from the functor once) and the members that need no derivatives.
template <class F>
class FunctorProblem : public Problem {
 public:
  static constexpr int kN = F::kParameters;
  static constexpr bool kLeastSquares = ResidualFunctorOf<F, double>;
  static constexpr bool kConstrained = ConstrainedFunctorOf<F, double>;

  // Throws std::invalid_argument when a dynamic size is below 1, or `start` (or the functor's
  // bounds) has other than the parameter count's entries.
  FunctorProblem(std::string name, Eigen::VectorXd start, F functor = F{})
      : functor_(std::move(functor)),
        name_(std::move(name)),
        start_(std::move(start)),
        n_(Parameters()),
        rows_(Rows()),
        constraints_(ConstraintRows()) {
    if (start_.size() != n_) Refuse("the start", start_.size());
    if constexpr (BoundedFunctor<F>) {
      const Eigen::Index lower = functor_.lower_bounds().size();
      const Eigen::Index upper = functor_.upper_bounds().size();
      if (lower != n_) Refuse("lower_bounds()", lower);
      if (upper != n_) Refuse("upper_bounds()", upper);
    }
  }

  std::string name() const override { return name_; }
  int parameter_count() const override { return n_; }
  int residual_count() const override { return rows_; }
  int constraint_count() const override { return constraints_; }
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
  // A size the functor gives at run time, at least 1.
  int Checked(int size, const char* what) const {
    if (size < 1) {
      throw std::invalid_argument(name_ + ": " + what + " is " + std::to_string(size) +
                                  ", not at least 1");
    }
    return size;
  }
  int Parameters() const {
    if constexpr (F::kParameters == kDynamic) {
      return Checked(functor_.parameter_count(), "parameter_count()");
    } else {
      return F::kParameters;
    }
  }
  int Rows() const {
    if constexpr (!kLeastSquares) {
      return 0;
    } else if constexpr (F::kResiduals == kDynamic) {
      return Checked(functor_.residual_count(), "residual_count()");
    } else {
      return F::kResiduals;
    }
  }
  int ConstraintRows() const {
    if constexpr (!kConstrained) {
      return 0;
    } else if constexpr (F::kConstraints == kDynamic) {
      return Checked(functor_.constraint_count(), "constraint_count()");
    } else {
      return F::kConstraints;
    }
  }
  void Refuse(const char* what, Eigen::Index size) const {
    throw std::invalid_argument(name_ + ": " + what + " has " + std::to_string(size) +
                                " entries, the functor's parameter count is " + std::to_string(n_));
  }
  std::string name_;
  Eigen::VectorXd start_;
  int n_;
  int rows_;
  int constraints_;
};

// `count` values in the buffer of this thread for `Value` (grown, never shrunk): the dynamic
// sizes' evaluations allocate on a thread's first call only.
template <class Value>
Value* Scratch(std::size_t count) {
  thread_local std::vector<Value> buffer;
  if (buffer.size() < count) buffer.resize(count);
  return buffer.data();
}

// y = f(x) and its row-major Jacobian (rows × n) with Jets: one evaluation with Jets of kN
// derivatives when the parameter count is fixed, else one per kJetStride parameters. kRows > 0
// keeps the values on the stack; kDynamic rows use the thread's scratch buffer.
template <int kN, int kRows, class Call>
bool JetEvaluation(int n, int rows, const double* x, double* values, double* jacobian,
                   const Call& call) {
  if constexpr (kN > 0) {
    using Jet = ceres::Jet<double, kN>;
    std::array<Jet, kN> xj;
    for (int j = 0; j < kN; ++j) xj[static_cast<std::size_t>(j)] = Jet(x[j], j);
    std::array<Jet, (kRows > 0 ? kRows : 1)> fixed_rows;
    Jet* yj = kRows > 0 ? fixed_rows.data() : Scratch<Jet>(static_cast<std::size_t>(rows));
    if (!call(xj.data(), yj)) return false;
    for (int i = 0; i < rows; ++i) {
      values[i] = yj[i].a;
      for (int j = 0; j < kN; ++j) jacobian[i * kN + j] = yj[i].v(j);
    }
    return true;
  } else {
    using Jet = ceres::Jet<double, kJetStride>;
    Jet* xj = Scratch<Jet>(static_cast<std::size_t>(n) + static_cast<std::size_t>(rows));
    Jet* yj = xj + n;
    for (int first = 0; first < n; first += kJetStride) {
      for (int j = 0; j < n; ++j) {
        xj[j] = j >= first && j < first + kJetStride ? Jet(x[j], j - first) : Jet(x[j]);
      }
      if (!call(xj, yj)) return false;
      const int width = std::min(kJetStride, n - first);
      for (int i = 0; i < rows; ++i) {
        values[i] = yj[i].a;
        for (int k = 0; k < width; ++k) jacobian[i * n + first + k] = yj[i].v(k);
      }
    }
    return true;
  }
}

}  // namespace internal

template <class F>
class AutoDiffProblem final : public internal::FunctorProblem<F> {
  using Base = internal::FunctorProblem<F>;
  using Jet = ceres::Jet<double, (F::kParameters > 0 ? F::kParameters : kJetStride)>;
  static constexpr bool kLeastSquares = ResidualFunctorOf<F, double> && ResidualFunctorOf<F, Jet>;
  static constexpr bool kScalar = ObjectiveFunctorOf<F, double> && ObjectiveFunctorOf<F, Jet>;
  static constexpr bool kConstrained =
      ConstrainedFunctorOf<F, double> && ConstrainedFunctorOf<F, Jet>;
  static_assert(HasParameters<F>,
                "AutoDiffProblem: the functor needs kParameters > 0, or kDynamic with "
                "int parameter_count() const");
  static_assert(kLeastSquares || kScalar,
                "AutoDiffProblem: the functor needs kResiduals > 0 (or kDynamic with "
                "int residual_count() const) with a templated "
                "bool operator()(const T* x, T* residuals) const, or a templated "
                "bool Objective(const T* x, T* value) const");

 public:
  using Base::Base;
  using Base::kN;

  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    if constexpr (kLeastSquares) {
      if (jacobian == nullptr) return this->functor_(x, residuals);
      return internal::JetEvaluation<kN, F::kResiduals>(
          this->parameter_count(), this->residual_count(), x, residuals, jacobian,
          [&](const Jet* xj, Jet* rj) { return this->functor_(xj, rj); });
    }
    return Problem::Residuals(x, residuals, jacobian);
  }
  bool Objective(const double* x, double* value, double* gradient) const override {
    if constexpr (kScalar) {
      if (gradient == nullptr) return this->functor_.Objective(x, value);
      return internal::JetEvaluation<kN, 1>(
          this->parameter_count(), 1, x, value, gradient,
          [&](const Jet* xj, Jet* fj) { return this->functor_.Objective(xj, fj); });
    }
    return Problem::Objective(x, value, gradient);
  }
  bool Constraints(const double* x, double* values, double* jacobian) const override {
    if constexpr (kConstrained) {
      if (jacobian == nullptr) return this->functor_.Constraints(x, values);
      return internal::JetEvaluation<kN, F::kConstraints>(
          this->parameter_count(), this->constraint_count(), x, values, jacobian,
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
  static_assert(HasParameters<F>,
                "NumericDiffProblem: the functor needs kParameters > 0, or kDynamic with "
                "int parameter_count() const");
  static_assert(kLeastSquares || kScalar,
                "NumericDiffProblem: the functor needs kResiduals > 0 (or kDynamic with "
                "int residual_count() const) with "
                "bool operator()(const double* x, double* residuals) const, or "
                "bool Objective(const double* x, double* value) const");

 public:
  using Base::Base;
  using Base::kN;

  bool Residuals(const double* x, double* residuals, double* jacobian) const override {
    if constexpr (kLeastSquares) {
      return Differentiated<F::kResiduals>(
          this->parameter_count(), this->residual_count(), x, residuals, jacobian,
          [&](const double* p, double* r) { return this->functor_(p, r); });
    }
    return Problem::Residuals(x, residuals, jacobian);
  }
  bool Objective(const double* x, double* value, double* gradient) const override {
    if constexpr (kScalar) {
      return Differentiated<1>(
          this->parameter_count(), 1, x, value, gradient,
          [&](const double* p, double* f) { return this->functor_.Objective(p, f); });
    }
    return Problem::Objective(x, value, gradient);
  }
  bool Constraints(const double* x, double* values, double* jacobian) const override {
    if constexpr (kConstrained) {
      return Differentiated<F::kConstraints>(
          this->parameter_count(), this->constraint_count(), x, values, jacobian,
          [&](const double* p, double* c) { return this->functor_.Constraints(p, c); });
    }
    return Problem::Constraints(x, values, jacobian);
  }

 private:
  // Eigen's compile-time size of a functor's size: itself, or Eigen::Dynamic for kDynamic.
  static constexpr int EigenSize(int size) { return size > 0 ? size : Eigen::Dynamic; }
  static constexpr int kEigenN = EigenSize(kN);

  // The functor in the shape NumericalDiff differentiates; a failed call at any of the
  // differencing points fails the evaluation.
  template <int kRows, class Call>
  struct Differencing {
    using Scalar = double;
    using InputType = Eigen::Matrix<double, kEigenN, 1>;
    using ValueType = Eigen::Matrix<double, EigenSize(kRows), 1>;
    using JacobianType = Eigen::Matrix<double, EigenSize(kRows), kEigenN>;
    enum { InputsAtCompileTime = kEigenN, ValuesAtCompileTime = EigenSize(kRows) };
    const Call* call;
    bool* failed;
    int n;
    int rows;
    int inputs() const { return n; }
    int values() const { return rows; }
    int operator()(const InputType& x, ValueType& y) const {
      if (!(*call)(x.data(), y.data())) *failed = true;
      return 0;
    }
  };

  template <int kRows, class Call>
  static bool Differentiated(int n, int rows, const double* x, double* values, double* jacobian,
                             const Call& call) {
    if (!call(x, values)) return false;
    if (jacobian == nullptr) return true;
    bool failed = false;
    using Functor = Differencing<kRows, Call>;
    const Functor functor{&call, &failed, n, rows};
    // epsfcn: NumericalDiff steps by sqrt(epsfcn) |x_j| (sqrt(epsfcn) where x_j = 0).
    const double cube_root_epsilon = std::cbrt(std::numeric_limits<double>::epsilon());
    Eigen::NumericalDiff<Functor, Eigen::Central> differences(
        functor, cube_root_epsilon * cube_root_epsilon);
    typename Functor::JacobianType jac(rows, n);
    differences.df(Eigen::Map<const typename Functor::InputType>(x, n), jac);
    if (failed) return false;
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        jacobian, rows, n) = jac;
    return true;
  }
};

}  // namespace suspopt

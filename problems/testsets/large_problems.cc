#include "problems/testsets/large_problems.h"

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "core/opt/sparse_autodiff_problem.h"

namespace suspopt {
namespace {

using std::exp;  // for the Jets, ceres::exp by argument-dependent lookup

// What the MGH functions share: n equations in n unknowns.
struct SquareSystem {
  int n;
  int parameter_count() const { return n; }
  int residual_count() const { return n; }
};

// The unknowns i − below to i + above that exist.
void Band(int i, int below, int above, int n, std::vector<int>* v) {
  for (int j = std::max(0, i - below); j <= std::min(n - 1, i + above); ++j) v->push_back(j);
}

// MGH 21: r_{2k} = 10 (x_{2k+1} − x_{2k}²), r_{2k+1} = 1 − x_{2k}; x* = 1; x0 = (−1.2, 1, ...).
struct ExtendedRosenbrock : SquareSystem {
  static constexpr int kMaxVariables = 2;
  void Variables(int i, std::vector<int>* v) const {
    v->push_back(i - i % 2);
    if (i % 2 == 0) v->push_back(i + 1);
  }
  template <class T>
  T Residual(int i, const T* v) const {
    return i % 2 == 0 ? T(10.0) * (v[1] - v[0] * v[0]) : T(1.0) - v[0];
  }
  Eigen::VectorXd start() const {
    Eigen::VectorXd x(n);
    for (int k = 0; k < n; ++k) x[k] = k % 2 == 0 ? -1.2 : 1.0;
    return x;
  }
};

// MGH 30: r_i = (3 − 2 x_i) x_i − x_{i−1} − 2 x_{i+1} + 1, x_0 = x_{n+1} = 0; x0 = −1.
struct BroydenTridiagonal : SquareSystem {
  static constexpr int kMaxVariables = 3;
  void Variables(int i, std::vector<int>* v) const { Band(i, 1, 1, n, v); }
  template <class T>
  T Residual(int i, const T* v) const {
    const int c = i > 0 ? 1 : 0;  // where x_i sits among the variables
    T r = (T(3.0) - T(2.0) * v[c]) * v[c] + T(1.0);
    if (i > 0) r -= v[0];
    if (i < n - 1) r -= T(2.0) * v[c + 1];
    return r;
  }
  Eigen::VectorXd start() const { return Eigen::VectorXd::Constant(n, -1.0); }
};

// MGH 31: r_i = x_i (2 + 5 x_i²) + 1 − Σ_{j ∈ J_i} x_j (1 + x_j), J_i = {j ≠ i : i − 5 ≤ j ≤ i +
// 1}; x0 = −1.
struct BroydenBanded : SquareSystem {
  static constexpr int kMaxVariables = 7;
  void Variables(int i, std::vector<int>* v) const { Band(i, 5, 1, n, v); }
  template <class T>
  T Residual(int i, const T* v) const {
    const int first = std::max(0, i - 5);
    const int last = std::min(n - 1, i + 1);
    const T& xi = v[i - first];
    T r = xi * (T(2.0) + T(5.0) * xi * xi) + T(1.0);
    for (int j = first; j <= last; ++j) {
      if (j != i) r -= v[j - first] * (T(1.0) + v[j - first]);
    }
    return r;
  }
  Eigen::VectorXd start() const { return Eigen::VectorXd::Constant(n, -1.0); }
};

// MGH 28: r_i = 2 x_i − x_{i−1} − x_{i+1} + h² (x_i + t_i + 1)³ / 2, h = 1/(n + 1), t_i = i h,
// x_0 = x_{n+1} = 0; x0_i = t_i (t_i − 1).
struct DiscreteBoundaryValue : SquareSystem {
  static constexpr int kMaxVariables = 3;
  double h() const { return 1.0 / (n + 1); }
  void Variables(int i, std::vector<int>* v) const { Band(i, 1, 1, n, v); }
  template <class T>
  T Residual(int i, const T* v) const {
    const int c = i > 0 ? 1 : 0;
    const double t = (i + 1) * h();
    const T u = v[c] + T(t + 1.0);
    T r = T(2.0) * v[c] + T(0.5 * h() * h()) * u * u * u;
    if (i > 0) r -= v[0];
    if (i < n - 1) r -= v[c + 1];
    return r;
  }
  Eigen::VectorXd start() const {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) {
      const double t = (i + 1) * h();
      x[i] = t * (t - 1.0);
    }
    return x;
  }
};

// COPS' Bratu problem as its equations: −Δu = λ eᵘ on the unit square, u = 0 on its edge, the
// five-point Laplacian on an m × m grid of interior points (h = 1/(m + 1)), λ = 5 (below the
// turning point λ* ≈ 6.81, where the lower solution exists): r = (4 u − Σ neighbours) / h² − λ eᵘ;
// u0 = 0.
struct Bratu {
  static constexpr int kMaxVariables = 5;
  static constexpr double kLambda = 5.0;
  int m;
  int parameter_count() const { return m * m; }
  int residual_count() const { return m * m; }
  void Variables(int i, std::vector<int>* v) const {
    const int row = i / m, col = i % m;
    if (row > 0) v->push_back(i - m);
    if (col > 0) v->push_back(i - 1);
    v->push_back(i);
    if (col < m - 1) v->push_back(i + 1);
    if (row < m - 1) v->push_back(i + m);
  }
  template <class T>
  T Residual(int i, const T* v) const {
    const int row = i / m, col = i % m;
    const int c = (row > 0 ? 1 : 0) + (col > 0 ? 1 : 0);  // where u_i sits
    const int count = c + 1 + (col < m - 1 ? 1 : 0) + (row < m - 1 ? 1 : 0);
    T neighbours = T(0.0);
    for (int k = 0; k < count; ++k) {
      if (k != c) neighbours += v[k];
    }
    const double h = 1.0 / (m + 1);
    return (T(4.0) * v[c] - neighbours) * T(1.0 / (h * h)) - T(kLambda) * exp(v[c]);
  }
  Eigen::VectorXd start() const { return Eigen::VectorXd::Zero(m * m); }
};

template <class F>
std::unique_ptr<Problem> Made(const std::string& name, F functor) {
  const int n = functor.parameter_count();
  return std::make_unique<SparseAutoDiffProblem<F>>(name + "_n" + std::to_string(n),
                                                    std::move(functor));
}

}  // namespace

const std::vector<std::string>& LargeProblemNames() {
  static const std::vector<std::string> names = {"extended_rosenbrock", "broyden_tridiagonal",
                                                 "broyden_banded", "discrete_boundary_value",
                                                 "bratu"};
  return names;
}

std::unique_ptr<Problem> MakeLargeProblem(const std::string& name, int n) {
  if (n < 4 || n > 10000000) {
    throw InputError("a large problem has 4 to 10^7 unknowns, not " + std::to_string(n));
  }
  if (name == "extended_rosenbrock") return Made(name, ExtendedRosenbrock{{n - n % 2}});
  if (name == "broyden_tridiagonal") return Made(name, BroydenTridiagonal{{n}});
  if (name == "broyden_banded") return Made(name, BroydenBanded{{n}});
  if (name == "discrete_boundary_value") return Made(name, DiscreteBoundaryValue{{n}});
  if (name == "bratu") {
    return Made(name, Bratu{.m = static_cast<int>(std::floor(std::sqrt(static_cast<double>(n))))});
  }
  throw InputError("no large problem '" + name + "'");
}

}  // namespace suspopt

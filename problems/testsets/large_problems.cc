#include "problems/testsets/large_problems.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/common/error.h"
#include "core/opt/sparse_autodiff_objective.h"
#include "core/opt/sparse_autodiff_problem.h"

namespace suspopt {
namespace {

using std::exp;  // for the Jets, ceres::exp and ceres::sqrt by argument-dependent lookup
using std::sqrt;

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

// MGH 29, the discrete integral equation, lifted so that its Jacobian is sparse: MGH's residual
//   x_i + (h/2) [(1 − t_i) Σ_{j ≤ i} t_j c_j³ + t_i Σ_{j > i} (1 − t_j) c_j³],  c_j = x_j + t_j +
//   1,
// h = 1/(k + 1), t_i = i h, depends on every x_j; with the two sums as unknowns of their own,
// s_i = Σ_{j ≤ i} t_j c_j³ and a_i = Σ_{j > i} (1 − t_j) c_j³, each residual reads three:
//   x_i + (h/2) [(1 − t_i) s_i + t_i a_i],
//   s_i − s_{i−1} − t_i c_i³                 (s_0 = 0),
//   a_i − a_{i+1} − (1 − t_{i+1}) c_{i+1}³   (a_k = 0: the last row is a_k itself).
// At a zero of these 3k residuals the sums are MGH's and x solves MGH's k equations, so f* = 0 and
// x* is MGH's. Unknowns (x_i, s_i, a_i) per i, in that order; x0 as MGH's, x0_i = t_i (t_i − 1),
// with its own sums.
struct DiscreteIntegralEquation {
  static constexpr int kMaxVariables = 3;
  int k;  // MGH's n
  int parameter_count() const { return 3 * k; }
  int residual_count() const { return 3 * k; }
  double h() const { return 1.0 / (k + 1); }
  double t(int i) const { return (i + 1) * h(); }  // 0-based i
  void Variables(int row, std::vector<int>* v) const {
    const int i = row / 3;
    switch (row % 3) {
      case 0:  // MGH's residual: x_i, s_i, a_i
        v->insert(v->end(), {3 * i, 3 * i + 1, 3 * i + 2});
        break;
      case 1:  // the s recursion: s_{i−1}, x_i, s_i
        if (i > 0) v->push_back(3 * i - 2);
        v->insert(v->end(), {3 * i, 3 * i + 1});
        break;
      default:  // the a recursion: a_i, x_{i+1}, a_{i+1}
        v->push_back(3 * i + 2);
        if (i < k - 1) v->insert(v->end(), {3 * i + 3, 3 * i + 5});
        break;
    }
  }
  template <class T>
  T Residual(int row, const T* v) const {
    const int i = row / 3;
    const auto cube = [&](const T& x, int j) {
      const T c = x + T(t(j) + 1.0);
      return c * c * c;
    };
    switch (row % 3) {
      case 0:
        return v[0] + T(0.5 * h()) * (T(1.0 - t(i)) * v[1] + T(t(i)) * v[2]);
      case 1:
        return i > 0 ? v[2] - v[0] - T(t(i)) * cube(v[1], i) : v[1] - T(t(i)) * cube(v[0], i);
      default:
        return i < k - 1 ? v[0] - v[2] - T(1.0 - t(i + 1)) * cube(v[1], i + 1) : v[0];
    }
  }
  Eigen::VectorXd start() const {
    Eigen::VectorXd z(3 * k);
    for (int i = 0; i < k; ++i) z[3 * i] = t(i) * (t(i) - 1.0);
    const auto term = [&](int j) { return std::pow(z[3 * j] + t(j) + 1.0, 3); };
    double below = 0.0;
    for (int i = 0; i < k; ++i) {
      below += t(i) * term(i);
      z[3 * i + 1] = below;
    }
    double above = 0.0;
    for (int i = k - 1; i >= 0; --i) {
      z[3 * i + 2] = above;
      above += (1.0 - t(i)) * term(i);
    }
    return z;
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

// After COPS' minimal surface with obstacle: the area of the surface v over the unit square,
// piecewise linear on the triangles of an (m + 1) × (m + 1) grid of cells (h = 1/(m + 1)), each
// cell split into a lower and an upper triangle whose area is (h²/2) √(1 + (Δ_x v/h)² +
// (Δ_y v/h)²) with the differences along its two legs; v on the edge is v_D = 1 − (2x − 1)² for
// y = 0 and y = 1 and 0 for x = 0 and x = 1; the obstacle v ≥ 1 on [1/4, 3/4]², v ≥ 0
// elsewhere (bounds); v0 = 1 − (2x − 1)², which the solve protocol lifts onto the obstacle. The
// unknowns are the m² interior values, row by row (i along x fastest); an element's variables are
// its interior corners.
struct MinimalSurface {
  static constexpr int kMaxVariables = 3;
  int m;
  int parameter_count() const { return m * m; }
  int element_count() const { return 2 * (m + 1) * (m + 1); }
  double h() const { return 1.0 / (m + 1); }
  bool interior(int i, int j) const { return i >= 1 && i <= m && j >= 1 && j <= m; }
  int index(int i, int j) const { return (i - 1) + m * (j - 1); }
  double edge(int i, int j) const {  // v_D at grid node (i, j) of the edge
    const double x = i * h();
    return j == 0 || j == m + 1 ? 1.0 - (2.0 * x - 1.0) * (2.0 * x - 1.0) : 0.0;
  }
  // Element e's corners (i, j), in ascending order of their unknowns: a lower triangle's right
  // angle first, then its x and its y neighbour; an upper triangle's y neighbour, x neighbour,
  // then its right angle. The right angle is corner `Corner(..., 0)` of the legs below.
  std::array<std::array<int, 2>, 3> Corners(int e) const {
    const int cells = (m + 1) * (m + 1);
    if (e < cells) {
      const int i = e % (m + 1), j = e / (m + 1);
      return {{{i, j}, {i + 1, j}, {i, j + 1}}};
    }
    const int i = 1 + (e - cells) % (m + 1), j = 1 + (e - cells) / (m + 1);
    return {{{i, j - 1}, {i - 1, j}, {i, j}}};
  }
  void Variables(int e, std::vector<int>* v) const {
    for (const auto& [i, j] : Corners(e)) {
      if (interior(i, j)) v->push_back(index(i, j));
    }
  }
  template <class T>
  T Element(int e, const T* v) const {
    std::array<T, 3> corner;
    int k = 0;
    const auto corners = Corners(e);
    for (int c = 0; c < 3; ++c) {
      const auto [i, j] = corners[static_cast<std::size_t>(c)];
      corner[static_cast<std::size_t>(c)] = interior(i, j) ? v[k++] : Constant<T>(edge(i, j));
    }
    const bool lower = e < (m + 1) * (m + 1);
    const T& right = lower ? corner[0] : corner[2];  // the right angle's value
    const T& along_x = corner[1];
    const T& along_y = lower ? corner[2] : corner[0];
    const T dx = (along_x - right) * Constant<T>(1.0 / h()),
            dy = (along_y - right) * Constant<T>(1.0 / h());
    return Constant<T>(0.5 * h() * h()) * sqrt(Constant<T>(1.0) + dx * dx + dy * dy);
  }
  Eigen::VectorXd start() const {
    Eigen::VectorXd v(m * m);
    for (int j = 1; j <= m; ++j) {
      for (int i = 1; i <= m; ++i) {
        const double x = i * h();
        v(index(i, j)) = 1.0 - (2.0 * x - 1.0) * (2.0 * x - 1.0);
      }
    }
    return v;
  }
  Eigen::VectorXd lower_bounds() const {
    Eigen::VectorXd lower(m * m);
    for (int j = 1; j <= m; ++j) {
      for (int i = 1; i <= m; ++i) {
        const bool on = std::abs(i * h() - 0.5) <= 0.25 && std::abs(j * h() - 0.5) <= 0.25;
        lower(index(i, j)) = on ? 1.0 : 0.0;
      }
    }
    return lower;
  }
};

template <class F>
std::unique_ptr<Problem> Made(const std::string& name, F functor) {
  const int n = functor.parameter_count();
  if constexpr (requires(const F& f) { f.element_count(); }) {
    return std::make_unique<SparseAutoDiffObjective<F>>(name + "_n" + std::to_string(n),
                                                        std::move(functor));
  } else {
    return std::make_unique<SparseAutoDiffProblem<F>>(name + "_n" + std::to_string(n),
                                                      std::move(functor));
  }
}

// The side of the largest m × m grid with m² ≤ n.
int GridSide(int n) { return static_cast<int>(std::floor(std::sqrt(static_cast<double>(n)))); }

}  // namespace

const std::vector<std::string>& LargeProblemNames() {
  static const std::vector<std::string> names = {
      "extended_rosenbrock",     "broyden_tridiagonal",        "broyden_banded",
      "discrete_boundary_value", "discrete_integral_equation", "bratu",
      "minimal_surface"};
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
  if (name == "discrete_integral_equation") {
    return Made(name, DiscreteIntegralEquation{.k = std::max(1, n / 3)});
  }
  if (name == "bratu") return Made(name, Bratu{.m = GridSide(n)});
  if (name == "minimal_surface") return Made(name, MinimalSurface{.m = GridSide(n)});
  throw InputError("no large problem '" + name + "'");
}

}  // namespace suspopt

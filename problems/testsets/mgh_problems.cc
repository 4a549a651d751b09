#include "problems/testsets/mgh_problems.h"

#include <array>
#include <cmath>
#include <numbers>
#include <unsupported/Eigen/AutoDiff>

#include "core/common/error.h"

namespace suspopt {
namespace {

// Forward-mode duals with room for the largest standard dimension (12, extended Powell).
constexpr int kMaxParameters = 12;
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxParameters, 1>>;
// Duals of duals, for second derivatives (forward over forward).
using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<Dual, Eigen::Dynamic, 1, 0, kMaxParameters, 1>>;

// The residuals r(x) of one function, for n parameters and m residuals. The formulas are the
// paper's (section 3), written from its text; t, y and the other data likewise.
template <typename T>
using Residuals = void (*)(const T* x, T* r, int n, int m);

using std::atan2, std::cos, std::exp, std::log, std::sin, std::sqrt;

// The value of a number or a dual, for the branches of a piecewise definition.
double Value(double v) { return v; }
double Value(const Dual& v) { return v.value(); }
double Value(const Nested& v) { return v.value().value(); }

template <typename T>
void Rosenbrock(const T* x, T* r, int, int) {  // 1
  r[0] = 10.0 * (x[1] - x[0] * x[0]);
  r[1] = 1.0 - x[0];
}

template <typename T>
void FreudensteinRoth(const T* x, T* r, int, int) {  // 2
  r[0] = -13.0 + x[0] + ((5.0 - x[1]) * x[1] - 2.0) * x[1];
  r[1] = -29.0 + x[0] + ((x[1] + 1.0) * x[1] - 14.0) * x[1];
}

template <typename T>
void PowellBadlyScaled(const T* x, T* r, int, int) {  // 3
  r[0] = 1e4 * x[0] * x[1] - 1.0;
  r[1] = exp(-x[0]) + exp(-x[1]) - 1.0001;
}

template <typename T>
void BrownBadlyScaled(const T* x, T* r, int, int) {  // 4
  r[0] = x[0] - 1e6;
  r[1] = x[1] - 2e-6;
  r[2] = x[0] * x[1] - 2.0;
}

template <typename T>
void Beale(const T* x, T* r, int, int) {  // 5
  const double y[3] = {1.5, 2.25, 2.625};
  T power = x[1];
  for (int i = 0; i < 3; ++i) {
    r[i] = y[i] - x[0] * (1.0 - power);
    power = power * x[1];
  }
}

template <typename T>
void JennrichSampson(const T* x, T* r, int, int m) {  // 6
  for (int i = 1; i <= m; ++i)
    r[i - 1] = 2.0 + 2.0 * i - (exp(double(i) * x[0]) + exp(double(i) * x[1]));
}

template <typename T>
void HelicalValley(const T* x, T* r, int, int) {  // 7
  const double x1 = Value(x[0]);
  T theta;
  if (x1 > 0.0) {
    theta = atan2(x[1], x[0]) / (2.0 * std::numbers::pi);  // arctan(x2 / x1)
  } else if (x1 < 0.0) {
    theta = atan2(T(-x[1]), T(-x[0])) / (2.0 * std::numbers::pi) + 0.5;
  } else {
    theta = x[1] * 0.0 + (Value(x[1]) >= 0.0 ? 0.25 : -0.25);
  }
  r[0] = 10.0 * (x[2] - 10.0 * theta);
  r[1] = 10.0 * (sqrt(x[0] * x[0] + x[1] * x[1]) - 1.0);
  r[2] = x[2];
}

template <typename T>
void Bard(const T* x, T* r, int, int) {  // 8
  const double y[15] = {0.14, 0.18, 0.22, 0.25, 0.29, 0.32, 0.35, 0.39,
                        0.37, 0.58, 0.73, 0.96, 1.34, 2.10, 4.39};
  for (int i = 1; i <= 15; ++i) {
    const double u = i, v = 16 - i, w = std::min(u, v);
    r[i - 1] = y[i - 1] - (x[0] + u / (v * x[1] + w * x[2]));
  }
}

template <typename T>
void Gaussian(const T* x, T* r, int, int) {  // 9
  const double y[15] = {0.0009, 0.0044, 0.0175, 0.0540, 0.1295, 0.2420, 0.3521, 0.3989,
                        0.3521, 0.2420, 0.1295, 0.0540, 0.0175, 0.0044, 0.0009};
  for (int i = 1; i <= 15; ++i) {
    const double t = (8.0 - i) / 2.0;
    r[i - 1] = x[0] * exp(-x[1] * (t - x[2]) * (t - x[2]) / 2.0) - y[i - 1];
  }
}

template <typename T>
void Meyer(const T* x, T* r, int, int) {  // 10
  const double y[16] = {34780, 28610, 23650, 19630, 16370, 13720, 11540, 9744,
                        8261,  7030,  6005,  5147,  4427,  3820,  3307,  2872};
  for (int i = 1; i <= 16; ++i) {
    const double t = 45.0 + 5.0 * i;
    r[i - 1] = x[0] * exp(x[1] / (t + x[2])) - y[i - 1];
  }
}

template <typename T>
void GulfResearch(const T* x, T* r, int, int m) {  // 11
  for (int i = 1; i <= m; ++i) {
    const double t = i / 100.0;
    const double y = 25.0 + std::pow(-50.0 * std::log(t), 2.0 / 3.0);
    const T distance = Value(y - x[1]) >= 0.0 ? T(y - x[1]) : T(x[1] - y);
    // |y − x2|^x3 as exp(x3 log |y − x2|): automatic differentiation has no pow of two duals.
    r[i - 1] = exp(-exp(x[2] * log(distance)) / x[0]) - t;
  }
}

template <typename T>
void BoxThreeDimensional(const T* x, T* r, int, int m) {  // 12
  for (int i = 1; i <= m; ++i) {
    const double t = 0.1 * i;
    r[i - 1] = exp(-t * x[0]) - exp(-t * x[1]) - x[2] * (std::exp(-t) - std::exp(-10.0 * t));
  }
}

template <typename T>
void PowellSingular(const T* x, T* r, int, int) {  // 13
  r[0] = x[0] + 10.0 * x[1];
  r[1] = std::sqrt(5.0) * (x[2] - x[3]);
  r[2] = (x[1] - 2.0 * x[2]) * (x[1] - 2.0 * x[2]);
  r[3] = std::sqrt(10.0) * (x[0] - x[3]) * (x[0] - x[3]);
}

template <typename T>
void Wood(const T* x, T* r, int, int) {  // 14
  r[0] = 10.0 * (x[1] - x[0] * x[0]);
  r[1] = 1.0 - x[0];
  r[2] = std::sqrt(90.0) * (x[3] - x[2] * x[2]);
  r[3] = 1.0 - x[2];
  r[4] = std::sqrt(10.0) * (x[1] + x[3] - 2.0);
  r[5] = (x[1] - x[3]) / std::sqrt(10.0);
}

template <typename T>
void KowalikOsborne(const T* x, T* r, int, int) {  // 15
  const double y[11] = {0.1957, 0.1947, 0.1735, 0.1600, 0.0844, 0.0627,
                        0.0456, 0.0342, 0.0323, 0.0235, 0.0246};
  const double u[11] = {4.0, 2.0, 1.0, 0.5, 0.25, 0.167, 0.125, 0.1, 0.0833, 0.0714, 0.0625};
  for (int i = 0; i < 11; ++i) {
    r[i] = y[i] - x[0] * (u[i] * u[i] + u[i] * x[1]) / (u[i] * u[i] + u[i] * x[2] + x[3]);
  }
}

template <typename T>
void BrownDennis(const T* x, T* r, int, int m) {  // 16
  for (int i = 1; i <= m; ++i) {
    const double t = i / 5.0;
    const T a = x[0] + t * x[1] - std::exp(t);
    const T b = x[2] + x[3] * std::sin(t) - std::cos(t);
    r[i - 1] = a * a + b * b;
  }
}

template <typename T>
void Osborne1(const T* x, T* r, int, int) {  // 17
  const double y[33] = {0.844, 0.908, 0.932, 0.936, 0.925, 0.908, 0.881, 0.850, 0.818,
                        0.784, 0.751, 0.718, 0.685, 0.658, 0.628, 0.603, 0.580, 0.558,
                        0.538, 0.522, 0.506, 0.490, 0.478, 0.467, 0.457, 0.448, 0.438,
                        0.431, 0.424, 0.420, 0.414, 0.411, 0.406};
  for (int i = 1; i <= 33; ++i) {
    const double t = 10.0 * (i - 1);
    r[i - 1] = y[i - 1] - (x[0] + x[1] * exp(-t * x[3]) + x[2] * exp(-t * x[4]));
  }
}

template <typename T>
void BiggsExp6(const T* x, T* r, int, int m) {  // 18
  for (int i = 1; i <= m; ++i) {
    const double t = 0.1 * i;
    const double y = std::exp(-t) - 5.0 * std::exp(-10.0 * t) + 3.0 * std::exp(-4.0 * t);
    r[i - 1] = x[2] * exp(-t * x[0]) - x[3] * exp(-t * x[1]) + x[5] * exp(-t * x[4]) - y;
  }
}

template <typename T>
void Osborne2(const T* x, T* r, int, int) {  // 19
  const double y[65] = {1.366, 1.191, 1.112, 1.013, 0.991, 0.885, 0.831, 0.847, 0.786, 0.725, 0.746,
                        0.679, 0.608, 0.655, 0.616, 0.606, 0.602, 0.626, 0.651, 0.724, 0.649, 0.649,
                        0.694, 0.644, 0.624, 0.661, 0.612, 0.558, 0.533, 0.495, 0.500, 0.423, 0.395,
                        0.375, 0.372, 0.391, 0.396, 0.405, 0.428, 0.429, 0.523, 0.562, 0.607, 0.653,
                        0.672, 0.708, 0.633, 0.668, 0.645, 0.632, 0.591, 0.559, 0.597, 0.625, 0.739,
                        0.710, 0.729, 0.720, 0.636, 0.581, 0.428, 0.292, 0.162, 0.098, 0.054};
  for (int i = 1; i <= 65; ++i) {
    const double t = (i - 1) / 10.0;
    r[i - 1] = y[i - 1] - (x[0] * exp(-t * x[4]) + x[1] * exp(-(t - x[8]) * (t - x[8]) * x[5]) +
                           x[2] * exp(-(t - x[9]) * (t - x[9]) * x[6]) +
                           x[3] * exp(-(t - x[10]) * (t - x[10]) * x[7]));
  }
}

template <typename T>
void Watson(const T* x, T* r, int n, int) {  // 20
  for (int i = 1; i <= 29; ++i) {
    const double t = i / 29.0;
    T sum1 = x[0] * 0.0, sum2 = x[0] * 0.0;
    double power = 1.0;  // t^(j−1)
    for (int j = 1; j <= n; ++j) {
      if (j >= 2) sum1 = sum1 + (j - 1.0) * x[j - 1] * (power / t);  // (j−1) x_j t^(j−2)
      sum2 = sum2 + x[j - 1] * power;
      power *= t;
    }
    r[i - 1] = sum1 - sum2 * sum2 - 1.0;
  }
  r[29] = x[0];
  r[30] = x[1] - x[0] * x[0] - 1.0;
}

template <typename T>
void ExtendedRosenbrock(const T* x, T* r, int n, int) {  // 21
  for (int i = 0; i < n / 2; ++i) {
    r[2 * i] = 10.0 * (x[2 * i + 1] - x[2 * i] * x[2 * i]);
    r[2 * i + 1] = 1.0 - x[2 * i];
  }
}

template <typename T>
void ExtendedPowellSingular(const T* x, T* r, int n, int) {  // 22
  for (int i = 0; i < n / 4; ++i) PowellSingular(x + 4 * i, r + 4 * i, 4, 4);
}

template <typename T>
void PenaltyI(const T* x, T* r, int n, int) {  // 23
  const double a = std::sqrt(1e-5);
  T sum = x[0] * 0.0;
  for (int i = 0; i < n; ++i) {
    r[i] = a * (x[i] - 1.0);
    sum = sum + x[i] * x[i];
  }
  r[n] = sum - 0.25;
}

template <typename T>
void PenaltyII(const T* x, T* r, int n, int) {  // 24
  const double a = std::sqrt(1e-5);
  r[0] = x[0] - 0.2;
  for (int i = 2; i <= n; ++i) {
    const double y = std::exp(i / 10.0) + std::exp((i - 1) / 10.0);
    r[i - 1] = a * (exp(x[i - 1] / 10.0) + exp(x[i - 2] / 10.0) - y);
  }
  for (int i = n + 1; i < 2 * n; ++i) r[i - 1] = a * (exp(x[i - n] / 10.0) - std::exp(-0.1));
  T sum = x[0] * 0.0;
  for (int j = 1; j <= n; ++j) sum = sum + (n - j + 1.0) * x[j - 1] * x[j - 1];
  r[2 * n - 1] = sum - 1.0;
}

template <typename T>
void VariablyDimensioned(const T* x, T* r, int n, int) {  // 25
  T sum = x[0] * 0.0;
  for (int j = 1; j <= n; ++j) {
    r[j - 1] = x[j - 1] - 1.0;
    sum = sum + double(j) * (x[j - 1] - 1.0);
  }
  r[n] = sum;
  r[n + 1] = sum * sum;
}

template <typename T>
void Trigonometric(const T* x, T* r, int n, int) {  // 26
  T cosines = x[0] * 0.0;
  for (int j = 0; j < n; ++j) cosines = cosines + cos(x[j]);
  for (int i = 1; i <= n; ++i) {
    r[i - 1] = double(n) - cosines + double(i) * (1.0 - cos(x[i - 1])) - sin(x[i - 1]);
  }
}

template <typename T>
void BrownAlmostLinear(const T* x, T* r, int n, int) {  // 27
  T sum = x[0] * 0.0, product = x[0] * 0.0 + 1.0;
  for (int j = 0; j < n; ++j) {
    sum = sum + x[j];
    product = product * x[j];
  }
  for (int i = 0; i < n - 1; ++i) r[i] = x[i] + sum - (n + 1.0);
  r[n - 1] = product - 1.0;
}

template <typename T>
void DiscreteBoundaryValue(const T* x, T* r, int n, int) {  // 28
  const double h = 1.0 / (n + 1);
  for (int i = 1; i <= n; ++i) {
    const double t = i * h;
    const T before = i > 1 ? x[i - 2] : x[0] * 0.0;
    const T after = i < n ? x[i] : x[0] * 0.0;
    const T c = x[i - 1] + t + 1.0;
    r[i - 1] = 2.0 * x[i - 1] - before - after + h * h * c * c * c / 2.0;
  }
}

template <typename T>
void DiscreteIntegralEquation(const T* x, T* r, int n, int) {  // 29
  const double h = 1.0 / (n + 1);
  for (int i = 1; i <= n; ++i) {
    const double ti = i * h;
    T below = x[0] * 0.0, above = x[0] * 0.0;
    for (int j = 1; j <= n; ++j) {
      const double tj = j * h;
      const T c = x[j - 1] + tj + 1.0;
      if (j <= i) {
        below = below + tj * c * c * c;
      } else {
        above = above + (1.0 - tj) * c * c * c;
      }
    }
    r[i - 1] = x[i - 1] + h * ((1.0 - ti) * below + ti * above) / 2.0;
  }
}

template <typename T>
void BroydenTridiagonal(const T* x, T* r, int n, int) {  // 30
  for (int i = 0; i < n; ++i) {
    const T before = i > 0 ? x[i - 1] : x[0] * 0.0;
    const T after = i < n - 1 ? x[i + 1] : x[0] * 0.0;
    r[i] = (3.0 - 2.0 * x[i]) * x[i] - before - 2.0 * after + 1.0;
  }
}

template <typename T>
void BroydenBanded(const T* x, T* r, int n, int) {  // 31
  const int lower = 5, upper = 1;
  for (int i = 1; i <= n; ++i) {
    T sum = x[0] * 0.0;
    for (int j = std::max(1, i - lower); j <= std::min(n, i + upper); ++j) {
      if (j != i) sum = sum + x[j - 1] * (1.0 + x[j - 1]);
    }
    r[i - 1] = x[i - 1] * (2.0 + 5.0 * x[i - 1] * x[i - 1]) + 1.0 - sum;
  }
}

template <typename T>
void LinearFullRank(const T* x, T* r, int n, int m) {  // 32
  T sum = x[0] * 0.0;
  for (int j = 0; j < n; ++j) sum = sum + x[j];
  for (int i = 0; i < m; ++i) r[i] = (i < n ? x[i] : x[0] * 0.0) - 2.0 / m * sum - 1.0;
}

template <typename T>
void LinearRankOne(const T* x, T* r, int n, int m) {  // 33
  T sum = x[0] * 0.0;
  for (int j = 1; j <= n; ++j) sum = sum + double(j) * x[j - 1];
  for (int i = 1; i <= m; ++i) r[i - 1] = double(i) * sum - 1.0;
}

template <typename T>
void LinearRankOneZeroColumnsAndRows(const T* x, T* r, int n, int m) {  // 34
  T sum = x[0] * 0.0;
  for (int j = 2; j <= n - 1; ++j) sum = sum + double(j) * x[j - 1];
  r[0] = x[0] * 0.0 - 1.0;
  for (int i = 2; i <= m - 1; ++i) r[i - 1] = (i - 1.0) * sum - 1.0;
  r[m - 1] = x[0] * 0.0 - 1.0;
}

template <typename T>
void Chebyquad(const T* x, T* r, int n, int m) {  // 35
  // Shifted Chebyshev polynomials T_i(2x − 1) on [0, 1], by their recurrence.
  for (int i = 0; i < m; ++i) r[i] = x[0] * 0.0;
  for (int j = 0; j < n; ++j) {
    const T s = 2.0 * x[j] - 1.0;
    T previous = x[0] * 0.0 + 1.0, current = s;
    for (int i = 1; i <= m; ++i) {
      r[i - 1] = r[i - 1] + current / double(n);
      const T next = 2.0 * s * current - previous;
      previous = current;
      current = next;
    }
  }
  for (int i = 1; i <= m; ++i) {
    if (i % 2 == 0) r[i - 1] = r[i - 1] + 1.0 / (i * i - 1.0);  // ∫₀¹ T_i = −1/(i² − 1), i even
  }
}

struct Definition {
  const char* name;
  int number;
  int n;
  int m;
  std::vector<double> start;
  double f_star;  // Σ r² at the (global) minimum, as the paper gives it
  Residuals<double> plain;
  Residuals<Dual> dual;
  Residuals<Nested> nested;
};

#define SUSPOPT_MGH(f) &f<double>, &f<Dual>, &f<Nested>

std::vector<double> Repeated(std::vector<double> block, int n) {
  std::vector<double> x;
  while (static_cast<int>(x.size()) < n) x.insert(x.end(), block.begin(), block.end());
  x.resize(static_cast<std::size_t>(n));
  return x;
}

std::vector<double> Grid(int n, double (*at)(int j, int n)) {
  std::vector<double> x;
  for (int j = 1; j <= n; ++j) x.push_back(at(j, n));
  return x;
}

const std::vector<Definition>& Definitions() {
  static const std::vector<Definition> table = {
      {"rosenbrock", 1, 2, 2, {-1.2, 1.0}, 0.0, SUSPOPT_MGH(Rosenbrock)},
      {"freudenstein_roth", 2, 2, 2, {0.5, -2.0}, 0.0, SUSPOPT_MGH(FreudensteinRoth)},
      {"powell_badly_scaled", 3, 2, 2, {0.0, 1.0}, 0.0, SUSPOPT_MGH(PowellBadlyScaled)},
      {"brown_badly_scaled", 4, 2, 3, {1.0, 1.0}, 0.0, SUSPOPT_MGH(BrownBadlyScaled)},
      {"beale", 5, 2, 3, {1.0, 1.0}, 0.0, SUSPOPT_MGH(Beale)},
      {"jennrich_sampson", 6, 2, 10, {0.3, 0.4}, 124.362, SUSPOPT_MGH(JennrichSampson)},
      {"helical_valley", 7, 3, 3, {-1.0, 0.0, 0.0}, 0.0, SUSPOPT_MGH(HelicalValley)},
      {"bard", 8, 3, 15, {1.0, 1.0, 1.0}, 8.21487e-3, SUSPOPT_MGH(Bard)},
      {"gaussian", 9, 3, 15, {0.4, 1.0, 0.0}, 1.12793e-8, SUSPOPT_MGH(Gaussian)},
      {"meyer", 10, 3, 16, {0.02, 4000.0, 250.0}, 87.9458, SUSPOPT_MGH(Meyer)},
      {"gulf_research", 11, 3, 99, {5.0, 2.5, 0.15}, 0.0, SUSPOPT_MGH(GulfResearch)},
      {"box_3d", 12, 3, 10, {0.0, 10.0, 20.0}, 0.0, SUSPOPT_MGH(BoxThreeDimensional)},
      {"powell_singular", 13, 4, 4, {3.0, -1.0, 0.0, 1.0}, 0.0, SUSPOPT_MGH(PowellSingular)},
      {"wood", 14, 4, 6, {-3.0, -1.0, -3.0, -1.0}, 0.0, SUSPOPT_MGH(Wood)},
      {"kowalik_osborne",
       15,
       4,
       11,
       {0.25, 0.39, 0.415, 0.39},
       3.07505e-4,
       SUSPOPT_MGH(KowalikOsborne)},
      {"brown_dennis", 16, 4, 20, {25.0, 5.0, -5.0, -1.0}, 85822.2, SUSPOPT_MGH(BrownDennis)},
      {"osborne_1", 17, 5, 33, {0.5, 1.5, -1.0, 0.01, 0.02}, 5.46489e-5, SUSPOPT_MGH(Osborne1)},
      {"biggs_exp6", 18, 6, 13, {1.0, 2.0, 1.0, 1.0, 1.0, 1.0}, 0.0, SUSPOPT_MGH(BiggsExp6)},
      {"osborne_2",
       19,
       11,
       65,
       {1.3, 0.65, 0.65, 0.7, 0.6, 3.0, 5.0, 7.0, 2.0, 4.5, 5.5},
       4.01377e-2,
       SUSPOPT_MGH(Osborne2)},
      {"watson", 20, 6, 31, std::vector<double>(6, 0.0), 2.28767e-3, SUSPOPT_MGH(Watson)},
      {"extended_rosenbrock", 21, 10, 10, Repeated({-1.2, 1.0}, 10), 0.0,
       SUSPOPT_MGH(ExtendedRosenbrock)},
      {"extended_powell_singular", 22, 12, 12, Repeated({3.0, -1.0, 0.0, 1.0}, 12), 0.0,
       SUSPOPT_MGH(ExtendedPowellSingular)},
      {"penalty_1", 23, 10, 11, Grid(10, [](int j, int) { return double(j); }), 7.08765e-5,
       SUSPOPT_MGH(PenaltyI)},
      {"penalty_2", 24, 10, 20, std::vector<double>(10, 0.5), 2.93660e-4, SUSPOPT_MGH(PenaltyII)},
      {"variably_dimensioned", 25, 10, 12,
       Grid(10, [](int j, int n) { return 1.0 - double(j) / n; }), 0.0,
       SUSPOPT_MGH(VariablyDimensioned)},
      {"trigonometric", 26, 10, 10, std::vector<double>(10, 0.1), 0.0, SUSPOPT_MGH(Trigonometric)},
      {"brown_almost_linear", 27, 10, 10, std::vector<double>(10, 0.5), 0.0,
       SUSPOPT_MGH(BrownAlmostLinear)},
      {"discrete_boundary_value", 28, 10, 10,
       Grid(10,
            [](int j, int n) {
              const double t = double(j) / (n + 1);
              return t * (t - 1.0);
            }),
       0.0, SUSPOPT_MGH(DiscreteBoundaryValue)},
      {"discrete_integral_equation", 29, 10, 10,
       Grid(10,
            [](int j, int n) {
              const double t = double(j) / (n + 1);
              return t * (t - 1.0);
            }),
       0.0, SUSPOPT_MGH(DiscreteIntegralEquation)},
      {"broyden_tridiagonal", 30, 10, 10, std::vector<double>(10, -1.0), 0.0,
       SUSPOPT_MGH(BroydenTridiagonal)},
      {"broyden_banded", 31, 10, 10, std::vector<double>(10, -1.0), 0.0,
       SUSPOPT_MGH(BroydenBanded)},
      {"linear_full_rank", 32, 10, 20, std::vector<double>(10, 1.0), 10.0,
       SUSPOPT_MGH(LinearFullRank)},
      {"linear_rank_1", 33, 10, 20, std::vector<double>(10, 1.0), 20.0 * 19.0 / (2.0 * 41.0),
       SUSPOPT_MGH(LinearRankOne)},
      {"linear_rank_1_zero_columns_rows", 34, 10, 20, std::vector<double>(10, 1.0),
       (400.0 + 60.0 - 6.0) / (2.0 * 37.0), SUSPOPT_MGH(LinearRankOneZeroColumnsAndRows)},
      {"chebyquad", 35, 8, 8, Grid(8, [](int j, int n) { return double(j) / (n + 1); }), 3.51687e-3,
       SUSPOPT_MGH(Chebyquad)},
  };
  return table;
}

#undef SUSPOPT_MGH

class DefinedMghProblem final : public MghProblem {
 public:
  DefinedMghProblem(const Definition& d, double scale) : d_(d), scale_(scale) {}
  std::string name() const override {
    std::string name = "mgh:";
    name += d_.name;
    if (scale_ != 1.0) {
      name += scale_ == 10.0 ? "@10x0" : "@100x0";
    }
    return name;
  }
  int number() const override { return d_.number; }
  std::string short_name() const override { return d_.name; }
  double f_star() const override { return d_.f_star; }
  double start_scale() const override { return scale_; }
  int parameter_count() const override { return d_.n; }
  int residual_count() const override { return d_.m; }
  Eigen::VectorXd start() const override {
    return scale_ * Eigen::Map<const Eigen::VectorXd>(d_.start.data(), d_.n);
  }
  bool Residuals(const double* x, double* r, double* jacobian) const override {
    if (jacobian == nullptr) {
      d_.plain(x, r, d_.n, d_.m);
    } else {
      std::array<Dual, kMaxParameters> duals;
      for (int k = 0; k < d_.n; ++k) duals[static_cast<std::size_t>(k)] = Dual(x[k], d_.n, k);
      std::vector<Dual> out(static_cast<std::size_t>(d_.m));
      d_.dual(duals.data(), out.data(), d_.n, d_.m);
      for (int i = 0; i < d_.m; ++i) {
        const Dual& v = out[static_cast<std::size_t>(i)];
        r[i] = v.value();
        for (int k = 0; k < d_.n; ++k) {
          // A residual that does not depend on x (a constant) has no derivative vector.
          jacobian[i * d_.n + k] = v.derivatives().size() ? v.derivatives()(k) : 0.0;
        }
      }
    }
    for (int i = 0; i < d_.m; ++i) {
      if (!std::isfinite(r[i])) return false;
    }
    return true;
  }

  // The Hessian of ½‖r‖², Σ ∇r_i ∇r_iᵀ + r_i ∇²r_i, from duals of duals.
  bool has_hessian() const override { return true; }
  bool LagrangianHessian(const double* x, double objective_factor, const double*,
                         double* hessian) const override {
    const int n = d_.n;
    std::array<Nested, kMaxParameters> xs;
    for (int j = 0; j < n; ++j) {
      Nested& v = xs[static_cast<std::size_t>(j)];
      v.value() = Dual(x[j], n, j);
      v.derivatives().resize(n);
      for (int k = 0; k < n; ++k) {
        v.derivatives()(k) = Dual(k == j ? 1.0 : 0.0, Dual::DerType::Zero(n));
      }
    }
    std::vector<Nested> r(static_cast<std::size_t>(d_.m));
    d_.nested(xs.data(), r.data(), n, d_.m);
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> h(hessian, n,
                                                                                         n);
    h.setZero();
    for (const Nested& ri : r) {
      // A residual that does not depend on x has no derivatives at either level.
      if (ri.derivatives().size() == 0) continue;
      Eigen::VectorXd gradient(n);
      for (int a = 0; a < n; ++a) gradient(a) = ri.derivatives()(a).value();
      h += gradient * gradient.transpose();
      for (int a = 0; a < n; ++a) {
        const auto& row = ri.derivatives()(a).derivatives();
        if (row.size() == n) h.row(a) += ri.value().value() * row.transpose();
      }
    }
    h *= objective_factor;
    return h.allFinite();
  }

 private:
  const Definition& d_;
  double scale_;
};

}  // namespace

const std::vector<std::string>& MghProblemNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Definition& d : Definitions()) n.emplace_back(d.name);
    return n;
  }();
  return names;
}

std::unique_ptr<MghProblem> MakeMghProblem(const std::string& name, double start_scale) {
  if (start_scale != 1.0 && start_scale != 10.0 && start_scale != 100.0) {
    throw InputError("MGH starts are x0, 10 x0 and 100 x0; not " + std::to_string(start_scale));
  }
  for (const Definition& d : Definitions()) {
    if (name == d.name) return std::make_unique<DefinedMghProblem>(d, start_scale);
  }
  throw InputError("unknown Moré-Garbow-Hillstrom problem '" + name + "'");
}

double MghObjectiveError(const MghProblem& problem, double sum_of_squares) {
  return std::abs(sum_of_squares - problem.f_star()) / std::max(1.0, problem.f_star());
}

}  // namespace suspopt

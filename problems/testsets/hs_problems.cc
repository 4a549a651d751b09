#include "problems/testsets/hs_problems.h"

#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "core/common/error.h"

namespace suspopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt3 = std::sqrt(3.0);
const double kSqrt7 = std::sqrt(7.0);
constexpr double kPi = 3.14159265358979323846;

// A problem definition: n, m, start, optimum, bounds, constraint bounds and linearity, and the
// objective and constraints as templates over the scalar type.
struct Hs6 {
  static constexpr int n = 2, m = 1;
  static std::vector<double> x0() { return {-1.2, 1.0}; }
  static std::vector<double> xs() { return {1.0, 1.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {0.0}; }
  static std::vector<bool> linear() { return {false}; }
  template <typename T>
  static T f(const T* x) {
    return (1.0 - x[0]) * (1.0 - x[0]);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 10.0 * (x[1] - x[0] * x[0]);
  }
};

struct Hs14 {
  static constexpr int n = 2, m = 2;
  static std::vector<double> x0() { return {2.0, 2.0}; }
  static std::vector<double> xs() { return {0.5 * (kSqrt7 - 1.0), 0.25 * (kSqrt7 + 1.0)}; }
  static double fs() { return 9.0 - 2.875 * kSqrt7; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, 0.0}; }
  static std::vector<bool> linear() { return {false, true}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 1.0 - x[0] * x[0] / 4.0 - x[1] * x[1];
    g[1] = x[0] - 2.0 * x[1] + 1.0;
  }
};

struct Hs21 {
  static constexpr int n = 2, m = 1;
  static std::vector<double> x0() { return {-1.0, -1.0}; }
  static std::vector<double> xs() { return {2.0, 0.0}; }
  static double fs() { return -99.96; }
  static std::vector<double> lb() { return {2.0, -50.0}; }
  static std::vector<double> ub() { return {50.0, 50.0}; }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {kInf}; }
  static std::vector<bool> linear() { return {true}; }
  template <typename T>
  static T f(const T* x) {
    return 0.01 * x[0] * x[0] + x[1] * x[1] - 100.0;
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 10.0 * x[0] - x[1] - 10.0;
  }
};

struct Hs24 {
  static constexpr int n = 2, m = 3;
  static std::vector<double> x0() { return {1.0, 0.5}; }
  static std::vector<double> xs() { return {3.0, kSqrt3}; }
  static double fs() { return -1.0; }
  static std::vector<double> lb() { return {0.0, 0.0}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, kInf, kInf}; }
  static std::vector<bool> linear() { return {true, true, true}; }
  template <typename T>
  static T f(const T* x) {
    return ((x[0] - 3.0) * (x[0] - 3.0) - 9.0) * x[1] * x[1] * x[1] / (27.0 * kSqrt3);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] / kSqrt3 - x[1];
    g[1] = x[0] + kSqrt3 * x[1];
    g[2] = 6.0 - x[0] - kSqrt3 * x[1];
  }
};

struct Hs28 {
  static constexpr int n = 3, m = 1;
  static std::vector<double> x0() { return {-4.0, 1.0, 1.0}; }
  static std::vector<double> xs() { return {0.5, -0.5, 0.5}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return {-kInf, -kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf, kInf}; }
  static std::vector<double> cl() { return {1.0}; }
  static std::vector<double> cu() { return {1.0}; }
  static std::vector<bool> linear() { return {true}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] + x[1]) * (x[0] + x[1]) + (x[1] + x[2]) * (x[1] + x[2]);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + 2.0 * x[1] + 3.0 * x[2];
  }
};

struct Hs35 {
  static constexpr int n = 3, m = 1;
  static std::vector<double> x0() { return {0.5, 0.5, 0.5}; }
  static std::vector<double> xs() { return {4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0}; }
  static double fs() { return 1.0 / 9.0; }
  static std::vector<double> lb() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> ub() { return {kInf, kInf, kInf}; }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {kInf}; }
  static std::vector<bool> linear() { return {true}; }
  template <typename T>
  static T f(const T* x) {
    return 9.0 - 8.0 * x[0] - 6.0 * x[1] - 4.0 * x[2] + 2.0 * x[0] * x[0] + 2.0 * x[1] * x[1] +
           x[2] * x[2] + 2.0 * x[0] * x[1] + 2.0 * x[0] * x[2];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 3.0 - x[0] - x[1] - 2.0 * x[2];
  }
};

struct Hs38 {
  static constexpr int n = 4, m = 0;
  static std::vector<double> x0() { return {-3.0, -1.0, -3.0, -1.0}; }
  static std::vector<double> xs() { return {1.0, 1.0, 1.0, 1.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return {-10.0, -10.0, -10.0, -10.0}; }
  static std::vector<double> ub() { return {10.0, 10.0, 10.0, 10.0}; }
  static std::vector<double> cl() { return {}; }
  static std::vector<double> cu() { return {}; }
  static std::vector<bool> linear() { return {}; }
  template <typename T>
  static T f(const T* x) {
    const T a = x[1] - x[0] * x[0], b = x[3] - x[2] * x[2];
    return 100.0 * a * a + (1.0 - x[0]) * (1.0 - x[0]) + 90.0 * b * b +
           (1.0 - x[2]) * (1.0 - x[2]) +
           10.1 * ((x[1] - 1.0) * (x[1] - 1.0) + (x[3] - 1.0) * (x[3] - 1.0)) +
           19.8 * (x[1] - 1.0) * (x[3] - 1.0);
  }
  template <typename T>
  static void c(const T*, T*) {}
};

struct Hs43 {
  static constexpr int n = 4, m = 3;
  static std::vector<double> x0() { return {0.0, 0.0, 0.0, 0.0}; }
  static std::vector<double> xs() { return {0.0, 1.0, 2.0, -1.0}; }
  static double fs() { return -44.0; }
  static std::vector<double> lb() { return {-kInf, -kInf, -kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf, kInf, kInf}; }
  static std::vector<double> cl() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, kInf, kInf}; }
  static std::vector<bool> linear() { return {false, false, false}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] * x[0] + x[1] * x[1] + 2.0 * x[2] * x[2] + x[3] * x[3] - 5.0 * x[0] - 5.0 * x[1] -
           21.0 * x[2] + 7.0 * x[3];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 8.0 - x[0] * x[0] - x[1] * x[1] - x[2] * x[2] - x[3] * x[3] - x[0] + x[1] - x[2] + x[3];
    g[1] = 10.0 - x[0] * x[0] - 2.0 * x[1] * x[1] - x[2] * x[2] - 2.0 * x[3] * x[3] + x[0] + x[3];
    g[2] = 5.0 - 2.0 * x[0] * x[0] - x[1] * x[1] - x[2] * x[2] - 2.0 * x[0] + x[1] + x[3];
  }
};

struct Hs48 {
  static constexpr int n = 5, m = 2;
  static std::vector<double> x0() { return {3.0, 5.0, -3.0, 2.0, -2.0}; }
  static std::vector<double> xs() { return {1.0, 1.0, 1.0, 1.0, 1.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return std::vector<double>(5, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(5, kInf); }
  static std::vector<double> cl() { return {5.0, -3.0}; }
  static std::vector<double> cu() { return {5.0, -3.0}; }
  static std::vector<bool> linear() { return {true, true}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - x[2]) * (x[1] - x[2]) +
           (x[3] - x[4]) * (x[3] - x[4]);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + x[1] + x[2] + x[3] + x[4];
    g[1] = x[2] - 2.0 * (x[3] + x[4]);
  }
};

struct Hs51 {
  static constexpr int n = 5, m = 3;
  static std::vector<double> x0() { return {2.5, 0.5, 2.0, -1.0, 0.5}; }
  static std::vector<double> xs() { return {1.0, 1.0, 1.0, 1.0, 1.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return std::vector<double>(5, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(5, kInf); }
  static std::vector<double> cl() { return {4.0, 0.0, 0.0}; }
  static std::vector<double> cu() { return {4.0, 0.0, 0.0}; }
  static std::vector<bool> linear() { return {true, true, true}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - x[1]) * (x[0] - x[1]) + (x[1] + x[2] - 2.0) * (x[1] + x[2] - 2.0) +
           (x[3] - 1.0) * (x[3] - 1.0) + (x[4] - 1.0) * (x[4] - 1.0);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + 3.0 * x[1];
    g[1] = x[2] + x[3] - 2.0 * x[4];
    g[2] = x[1] - x[4];
  }
};

struct Hs71 {
  static constexpr int n = 4, m = 2;
  static std::vector<double> x0() { return {1.0, 5.0, 5.0, 1.0}; }
  static std::vector<double> xs() { return {1.0, 4.74299963, 3.82114998, 1.37940829}; }
  static double fs() { return 17.0140173; }
  static std::vector<double> lb() { return {1.0, 1.0, 1.0, 1.0}; }
  static std::vector<double> ub() { return {5.0, 5.0, 5.0, 5.0}; }
  static std::vector<double> cl() { return {25.0, 40.0}; }
  static std::vector<double> cu() { return {kInf, 40.0}; }
  static std::vector<bool> linear() { return {false, false}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[1] * x[2] * x[3];
    g[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
  }
};

struct Hs76 {
  static constexpr int n = 4, m = 3;
  static std::vector<double> x0() { return {0.5, 0.5, 0.5, 0.5}; }
  static std::vector<double> xs() { return {3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0}; }
  static double fs() { return -103.0 / 22.0; }
  static std::vector<double> lb() { return {0.0, 0.0, 0.0, 0.0}; }
  static std::vector<double> ub() { return std::vector<double>(4, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, kInf, kInf}; }
  static std::vector<bool> linear() { return {true, true, true}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] * x[0] + 0.5 * x[1] * x[1] + x[2] * x[2] + 0.5 * x[3] * x[3] - x[0] * x[2] +
           x[2] * x[3] - x[0] - 3.0 * x[1] + x[2] - x[3];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 5.0 - x[0] - 2.0 * x[1] - x[2] - x[3];
    g[1] = 4.0 - 3.0 * x[0] - x[1] - 2.0 * x[2] + x[3];
    g[2] = x[1] + 4.0 * x[2] - 1.5;
  }
};

// The problems added for the solver studies (Hock & Schittkowski 1981, numbers as there): bound-
// only, equality-only, infeasible starts (HS10, HS13, HS15, HS16) and degenerate ones (HS8's
// constant objective, HS13 where the constraint qualification fails, HS26's singular minimum).
// Optimal points and values as published; HS2 and HS11's points solved to double precision.
struct Hs1 {
  static constexpr int n = 2, m = 0;
  static std::vector<double> x0() { return {-2.0, 1.0}; }
  static std::vector<double> xs() { return {1.0, 1.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return {-kInf, -1.5}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {}; }
  static std::vector<double> cu() { return {}; }
  static std::vector<bool> linear() { return {}; }
  template <typename T>
  static T f(const T* x) {
    return 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1.0 - x[0]) * (1.0 - x[0]);
  }
  template <typename T>
  static void c(const T*, T*) {}
};

struct Hs2 : Hs1 {
  static std::vector<double> xs() { return {1.2243707487363524, 1.5}; }
  static double fs() { return 0.0504261879; }
  static std::vector<double> lb() { return {-kInf, 1.5}; }
};

struct Hs3 : Hs1 {
  static std::vector<double> x0() { return {10.0, 1.0}; }
  static std::vector<double> xs() { return {0.0, 0.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return {-kInf, 0.0}; }
  template <typename T>
  static T f(const T* x) {
    return x[1] + 1e-5 * (x[1] - x[0]) * (x[1] - x[0]);
  }
};

struct Hs4 : Hs1 {
  static std::vector<double> x0() { return {1.125, 0.125}; }
  static std::vector<double> xs() { return {1.0, 0.0}; }
  static double fs() { return 8.0 / 3.0; }
  static std::vector<double> lb() { return {1.0, 0.0}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] + 1.0) * (x[0] + 1.0) * (x[0] + 1.0) / 3.0 + x[1];
  }
};

struct Hs5 : Hs1 {
  static std::vector<double> x0() { return {0.0, 0.0}; }
  static std::vector<double> xs() { return {0.5 - kPi / 3.0, -0.5 - kPi / 3.0}; }
  static double fs() { return -0.5 * kSqrt3 - kPi / 3.0; }
  static std::vector<double> lb() { return {-1.5, -3.0}; }
  static std::vector<double> ub() { return {4.0, 3.0}; }
  template <typename T>
  static T f(const T* x) {
    using std::sin;
    return sin(x[0] + x[1]) + (x[0] - x[1]) * (x[0] - x[1]) - 1.5 * x[0] + 2.5 * x[1] + 1.0;
  }
};

struct Hs7 {
  static constexpr int n = 2, m = 1;
  static std::vector<double> x0() { return {2.0, 2.0}; }
  static std::vector<double> xs() { return {0.0, kSqrt3}; }
  static double fs() { return -kSqrt3; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {0.0}; }
  static std::vector<bool> linear() { return {false}; }
  template <typename T>
  static T f(const T* x) {
    using std::log;
    return log(1.0 + x[0] * x[0]) - x[1];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = (1.0 + x[0] * x[0]) * (1.0 + x[0] * x[0]) + x[1] * x[1] - 4.0;
  }
};

struct Hs8 {
  static constexpr int n = 2, m = 2;
  static std::vector<double> x0() { return {2.0, 1.0}; }
  static std::vector<double> xs() { return {4.601594917683296, 9.0 / 4.601594917683296}; }
  static double fs() { return -1.0; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {0.0, 0.0}; }
  static std::vector<bool> linear() { return {false, false}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] * 0.0 - 1.0;  // constant: a feasibility problem
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[0] + x[1] * x[1] - 25.0;
    g[1] = x[0] * x[1] - 9.0;
  }
};

struct Hs9 {
  static constexpr int n = 2, m = 1;
  static std::vector<double> x0() { return {0.0, 0.0}; }
  static std::vector<double> xs() { return {-3.0, -4.0}; }
  static double fs() { return -0.5; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {0.0}; }
  static std::vector<bool> linear() { return {true}; }
  template <typename T>
  static T f(const T* x) {
    using std::cos, std::sin;
    return sin(kPi * x[0] / 12.0) * cos(kPi * x[1] / 16.0);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 4.0 * x[0] - 3.0 * x[1];
  }
};

struct Hs10 {
  static constexpr int n = 2, m = 1;
  static std::vector<double> x0() { return {-10.0, 10.0}; }  // infeasible
  static std::vector<double> xs() { return {0.0, 1.0}; }
  static double fs() { return -1.0; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {kInf}; }
  static std::vector<bool> linear() { return {false}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] - x[1];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = -3.0 * x[0] * x[0] + 2.0 * x[0] * x[1] - x[1] * x[1] + 1.0;
  }
};

struct Hs11 : Hs10 {
  static std::vector<double> x0() { return {4.9, 0.1}; }
  static std::vector<double> xs() { return {1.2347728250532972, 1.5246639294901005}; }
  static double fs() { return -8.498464223; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - 5.0) * (x[0] - 5.0) + x[1] * x[1] - 25.0;
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = -x[0] * x[0] + x[1];
  }
};

struct Hs12 : Hs10 {
  static std::vector<double> x0() { return {0.0, 0.0}; }
  static std::vector<double> xs() { return {2.0, 3.0}; }
  static double fs() { return -30.0; }
  template <typename T>
  static T f(const T* x) {
    return 0.5 * x[0] * x[0] + x[1] * x[1] - x[0] * x[1] - 7.0 * x[0] - 7.0 * x[1];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 25.0 - 4.0 * x[0] * x[0] - x[1] * x[1];
  }
};

struct Hs13 : Hs10 {
  static std::vector<double> x0() { return {-2.0, -2.0}; }  // outside the bounds
  static std::vector<double> xs() { return {1.0, 0.0}; }
  static double fs() { return 1.0; }
  static std::vector<double> lb() { return {0.0, 0.0}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - 2.0) * (x[0] - 2.0) + x[1] * x[1];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = (1.0 - x[0]) * (1.0 - x[0]) * (1.0 - x[0]) - x[1];
  }
};

struct Hs15 {
  static constexpr int n = 2, m = 2;
  static std::vector<double> x0() { return {-2.0, 1.0}; }  // infeasible
  static std::vector<double> xs() { return {0.5, 2.0}; }
  static double fs() { return 306.5; }
  static std::vector<double> lb() { return {-kInf, -kInf}; }
  static std::vector<double> ub() { return {0.5, kInf}; }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, kInf}; }
  static std::vector<bool> linear() { return {false, false}; }
  template <typename T>
  static T f(const T* x) {
    return Hs1::f(x);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[1] - 1.0;
    g[1] = x[0] + x[1] * x[1];
  }
};

struct Hs16 : Hs15 {
  static std::vector<double> xs() { return {0.5, 0.25}; }
  static double fs() { return 0.25; }
  static std::vector<double> lb() { return {-0.5, -kInf}; }
  static std::vector<double> ub() { return {0.5, 1.0}; }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + x[1] * x[1];
    g[1] = x[0] * x[0] + x[1];
  }
};

struct Hs18 : Hs15 {
  static std::vector<double> x0() { return {2.0, 2.0}; }
  static std::vector<double> xs() { return {std::sqrt(250.0), std::sqrt(2.5)}; }
  static double fs() { return 5.0; }
  static std::vector<double> lb() { return {2.0, 0.0}; }
  static std::vector<double> ub() { return {50.0, 50.0}; }
  template <typename T>
  static T f(const T* x) {
    return 0.01 * x[0] * x[0] + x[1] * x[1];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[1] - 25.0;
    g[1] = x[0] * x[0] + x[1] * x[1] - 25.0;
  }
};

struct Hs22 : Hs15 {
  static std::vector<double> x0() { return {2.0, 2.0}; }
  static std::vector<double> xs() { return {1.0, 1.0}; }
  static double fs() { return 1.0; }
  static std::vector<double> ub() { return {kInf, kInf}; }
  static std::vector<bool> linear() { return {true, false}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = -x[0] - x[1] + 2.0;
    g[1] = -x[0] * x[0] + x[1];
  }
};

struct Hs23 {
  static constexpr int n = 2, m = 5;
  static std::vector<double> x0() { return {3.0, 1.0}; }
  static std::vector<double> xs() { return {1.0, 1.0}; }
  static double fs() { return 2.0; }
  static std::vector<double> lb() { return {-50.0, -50.0}; }
  static std::vector<double> ub() { return {50.0, 50.0}; }
  static std::vector<double> cl() { return std::vector<double>(5, 0.0); }
  static std::vector<double> cu() { return std::vector<double>(5, kInf); }
  static std::vector<bool> linear() { return {true, false, false, false, false}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] * x[0] + x[1] * x[1];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + x[1] - 1.0;
    g[1] = x[0] * x[0] + x[1] * x[1] - 1.0;
    g[2] = 9.0 * x[0] * x[0] + x[1] * x[1] - 9.0;
    g[3] = x[0] * x[0] - x[1];
    g[4] = x[1] * x[1] - x[0];
  }
};

struct Hs26 {
  static constexpr int n = 3, m = 1;
  static std::vector<double> x0() { return {-2.6, 2.0, 2.0}; }
  static std::vector<double> xs() { return {1.0, 1.0, 1.0}; }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return std::vector<double>(3, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(3, kInf); }
  static std::vector<double> cl() { return {0.0}; }
  static std::vector<double> cu() { return {0.0}; }
  static std::vector<bool> linear() { return {false}; }
  template <typename T>
  static T f(const T* x) {
    const T d = x[1] - x[2];
    return (x[0] - x[1]) * (x[0] - x[1]) + d * d * d * d;
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = (1.0 + x[1] * x[1]) * x[0] + x[2] * x[2] * x[2] * x[2] - 3.0;
  }
};

struct Hs29 : Hs26 {
  static std::vector<double> x0() { return {1.0, 1.0, 1.0}; }
  static std::vector<double> xs() { return {4.0, 2.0 * std::sqrt(2.0), 2.0}; }
  static double fs() { return -16.0 * std::sqrt(2.0); }
  static std::vector<double> cu() { return {kInf}; }
  template <typename T>
  static T f(const T* x) {
    return -x[0] * x[1] * x[2];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = -x[0] * x[0] - 2.0 * x[1] * x[1] - 4.0 * x[2] * x[2] + 48.0;
  }
};

struct Hs30 : Hs29 {
  static std::vector<double> xs() { return {1.0, 0.0, 0.0}; }
  static double fs() { return 1.0; }
  static std::vector<double> lb() { return {1.0, -10.0, -10.0}; }
  static std::vector<double> ub() { return {10.0, 10.0, 10.0}; }
  template <typename T>
  static T f(const T* x) {
    return x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[0] + x[1] * x[1] - 1.0;
  }
};

struct Hs31 : Hs29 {
  static std::vector<double> xs() { return {1.0 / kSqrt3, kSqrt3, 0.0}; }
  static double fs() { return 6.0; }
  static std::vector<double> lb() { return {-10.0, 1.0, -10.0}; }
  static std::vector<double> ub() { return {10.0, 10.0, 1.0}; }
  template <typename T>
  static T f(const T* x) {
    return 9.0 * x[0] * x[0] + x[1] * x[1] + 9.0 * x[2] * x[2];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[1] - 1.0;
  }
};

struct Hs32 {
  static constexpr int n = 3, m = 2;
  static std::vector<double> x0() { return {0.1, 0.7, 0.2}; }
  static std::vector<double> xs() { return {0.0, 0.0, 1.0}; }
  static double fs() { return 1.0; }
  static std::vector<double> lb() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> ub() { return std::vector<double>(3, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, 0.0}; }
  static std::vector<bool> linear() { return {false, true}; }
  template <typename T>
  static T f(const T* x) {
    const T a = x[0] + 3.0 * x[1] + x[2];
    return a * a + 4.0 * (x[0] - x[1]) * (x[0] - x[1]);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = 6.0 * x[1] + 4.0 * x[2] - x[0] * x[0] * x[0] - 3.0;
    g[1] = 1.0 - x[0] - x[1] - x[2];
  }
};

struct Hs34 {
  static constexpr int n = 3, m = 2;
  static std::vector<double> x0() { return {0.0, 1.05, 2.9}; }
  static std::vector<double> xs() { return {std::log(std::log(10.0)), std::log(10.0), 10.0}; }
  static double fs() { return -std::log(std::log(10.0)); }
  static std::vector<double> lb() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> ub() { return {100.0, 100.0, 10.0}; }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {kInf, kInf}; }
  static std::vector<bool> linear() { return {false, false}; }
  template <typename T>
  static T f(const T* x) {
    return -x[0];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    using std::exp;
    g[0] = x[1] - exp(x[0]);
    g[1] = x[2] - exp(x[1]);
  }
};

struct Hs39 {
  static constexpr int n = 4, m = 2;
  static std::vector<double> x0() { return {2.0, 2.0, 2.0, 2.0}; }
  static std::vector<double> xs() { return {1.0, 1.0, 0.0, 0.0}; }
  static double fs() { return -1.0; }
  static std::vector<double> lb() { return std::vector<double>(4, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(4, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {0.0, 0.0}; }
  static std::vector<bool> linear() { return {false, false}; }
  template <typename T>
  static T f(const T* x) {
    return -x[0];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[1] - x[0] * x[0] * x[0] - x[2] * x[2];
    g[1] = x[0] * x[0] - x[1] - x[3] * x[3];
  }
};

struct Hs40 {
  static constexpr int n = 4, m = 3;
  static std::vector<double> x0() { return {0.8, 0.8, 0.8, 0.8}; }
  static std::vector<double> xs() {
    return {std::pow(2.0, -1.0 / 3.0), std::pow(2.0, -0.5), std::pow(2.0, -11.0 / 12.0),
            std::pow(2.0, -0.25)};
  }
  static double fs() { return -0.25; }
  static std::vector<double> lb() { return std::vector<double>(4, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(4, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> cu() { return {0.0, 0.0, 0.0}; }
  static std::vector<bool> linear() { return {false, false, false}; }
  template <typename T>
  static T f(const T* x) {
    return -x[0] * x[1] * x[2] * x[3];
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] * x[0] * x[0] + x[1] * x[1] - 1.0;
    g[1] = x[0] * x[0] * x[3] - x[2];
    g[2] = x[3] * x[3] - x[1];
  }
};

struct Hs42 {
  static constexpr int n = 4, m = 2;
  static std::vector<double> x0() { return {1.0, 1.0, 1.0, 1.0}; }
  static std::vector<double> xs() { return {2.0, 2.0, 0.6 * std::sqrt(2.0), 0.8 * std::sqrt(2.0)}; }
  static double fs() { return 28.0 - 10.0 * std::sqrt(2.0); }
  static std::vector<double> lb() { return std::vector<double>(4, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(4, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {0.0, 0.0}; }
  static std::vector<bool> linear() { return {true, false}; }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 2.0) * (x[1] - 2.0) + (x[2] - 3.0) * (x[2] - 3.0) +
           (x[3] - 4.0) * (x[3] - 4.0);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] - 2.0;
    g[1] = x[2] * x[2] + x[3] * x[3] - 2.0;
  }
};

struct Hs49 {
  static constexpr int n = 5, m = 2;
  static std::vector<double> x0() { return {10.0, 7.0, 2.0, -3.0, 0.8}; }
  static std::vector<double> xs() { return std::vector<double>(5, 1.0); }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return std::vector<double>(5, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(5, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0}; }
  static std::vector<double> cu() { return {0.0, 0.0}; }
  static std::vector<bool> linear() { return {true, true}; }
  template <typename T>
  static T f(const T* x) {
    const T d3 = x[3] - 1.0, d4 = x[4] - 1.0;
    return (x[0] - x[1]) * (x[0] - x[1]) + (x[2] - 1.0) * (x[2] - 1.0) + d3 * d3 * d3 * d3 +
           d4 * d4 * d4 * d4 * d4 * d4;
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + x[1] + x[2] + 4.0 * x[3] - 7.0;
    g[1] = x[2] + 5.0 * x[4] - 6.0;
  }
};

struct Hs50 {
  static constexpr int n = 5, m = 3;
  static std::vector<double> x0() { return {35.0, -31.0, 11.0, 5.0, -5.0}; }
  static std::vector<double> xs() { return std::vector<double>(5, 1.0); }
  static double fs() { return 0.0; }
  static std::vector<double> lb() { return std::vector<double>(5, -kInf); }
  static std::vector<double> ub() { return std::vector<double>(5, kInf); }
  static std::vector<double> cl() { return {0.0, 0.0, 0.0}; }
  static std::vector<double> cu() { return {0.0, 0.0, 0.0}; }
  static std::vector<bool> linear() { return {true, true, true}; }
  template <typename T>
  static T f(const T* x) {
    const T d = x[2] - x[3];
    return (x[0] - x[1]) * (x[0] - x[1]) + (x[1] - x[2]) * (x[1] - x[2]) + d * d * d * d +
           (x[3] - x[4]) * (x[3] - x[4]);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + 2.0 * x[1] + 3.0 * x[2] - 6.0;
    g[1] = x[1] + 2.0 * x[2] + 3.0 * x[3] - 6.0;
    g[2] = x[2] + 2.0 * x[3] + 3.0 * x[4] - 6.0;
  }
};

struct Hs52 : Hs50 {
  static std::vector<double> x0() { return std::vector<double>(5, 2.0); }
  static std::vector<double> xs() {
    return {-33.0 / 349.0, 11.0 / 349.0, 180.0 / 349.0, -158.0 / 349.0, 11.0 / 349.0};
  }
  static double fs() { return 1859.0 / 349.0; }
  template <typename T>
  static T f(const T* x) {
    return (4.0 * x[0] - x[1]) * (4.0 * x[0] - x[1]) + (x[1] + x[2] - 2.0) * (x[1] + x[2] - 2.0) +
           (x[3] - 1.0) * (x[3] - 1.0) + (x[4] - 1.0) * (x[4] - 1.0);
  }
  template <typename T>
  static void c(const T* x, T* g) {
    g[0] = x[0] + 3.0 * x[1];
    g[1] = x[2] + x[3] - 2.0 * x[4];
    g[2] = x[1] - x[4];
  }
};

struct Hs53 : Hs52 {
  static std::vector<double> xs() {
    return {-33.0 / 43.0, 11.0 / 43.0, 27.0 / 43.0, -5.0 / 43.0, 11.0 / 43.0};
  }
  static double fs() { return 176.0 / 43.0; }
  static std::vector<double> lb() { return std::vector<double>(5, -10.0); }
  static std::vector<double> ub() { return std::vector<double>(5, 10.0); }
  template <typename T>
  static T f(const T* x) {
    return (x[0] - x[1]) * (x[0] - x[1]) + (x[1] + x[2] - 2.0) * (x[1] + x[2] - 2.0) +
           (x[3] - 1.0) * (x[3] - 1.0) + (x[4] - 1.0) * (x[4] - 1.0);
  }
};

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

template <class Def>
class HsProblemOf final : public HsProblem {
  using Gradient = Eigen::Matrix<double, Def::n, 1>;
  using Dual = Eigen::AutoDiffScalar<Gradient>;
  using Nested = Eigen::AutoDiffScalar<Eigen::Matrix<Dual, Def::n, 1>>;

 public:
  explicit HsProblemOf(std::string name) : name_(std::move(name)) {}
  std::string name() const override { return "hs:" + name_; }
  int parameter_count() const override { return Def::n; }
  Eigen::VectorXd start() const override { return ToVector(Def::x0()); }
  double f_star() const override { return Def::fs(); }
  Eigen::VectorXd x_star() const override { return ToVector(Def::xs()); }
  Eigen::VectorXd lower_bounds() const override { return ToVector(Def::lb()); }
  Eigen::VectorXd upper_bounds() const override { return ToVector(Def::ub()); }
  int constraint_count() const override { return Def::m; }
  Eigen::VectorXd constraint_lower() const override { return ToVector(Def::cl()); }
  Eigen::VectorXd constraint_upper() const override { return ToVector(Def::cu()); }
  bool constraint_is_linear(int i) const override {
    return Def::linear()[static_cast<std::size_t>(i)];
  }

  bool Objective(const double* x, double* value, double* gradient) const override {
    if (gradient == nullptr) {
      *value = Def::template f<double>(x);
    } else {
      const auto duals = Duals(x);
      const Dual f = Def::template f<Dual>(duals.data());
      *value = f.value();
      Eigen::Map<Eigen::Matrix<double, Def::n, 1>> out(gradient);
      out = f.derivatives();
    }
    return std::isfinite(*value);
  }

  // Forward over forward: a Dual of Duals carries every second derivative.
  bool has_hessian() const override { return true; }
  bool LagrangianHessian(const double* x, double objective_factor, const double* multipliers,
                         double* hessian) const override {
    std::array<Nested, Def::n> xs;
    for (int j = 0; j < Def::n; ++j) {
      xs[static_cast<std::size_t>(j)].value() = Dual(x[j], Def::n, j);
      auto& d = xs[static_cast<std::size_t>(j)].derivatives();
      for (int k = 0; k < Def::n; ++k) d(k) = Dual(k == j ? 1.0 : 0.0, Gradient::Zero());
    }
    Eigen::Map<Eigen::Matrix<double, Def::n, Def::n, Eigen::RowMajor>> h(hessian);
    const auto add = [&](const Nested& value, double factor) {
      for (int i = 0; i < Def::n; ++i) h.row(i) += factor * value.derivatives()(i).derivatives();
    };
    h.setZero();
    add(Def::template f<Nested>(xs.data()), objective_factor);
    if constexpr (Def::m > 0) {
      std::array<Nested, Def::m> g;
      Def::template c<Nested>(xs.data(), g.data());
      for (int i = 0; i < Def::m; ++i) add(g[static_cast<std::size_t>(i)], multipliers[i]);
    }
    return h.allFinite();
  }

  bool Constraints(const double* x, double* values, double* jacobian) const override {
    if constexpr (Def::m == 0) {
      return true;
    } else {
      if (jacobian == nullptr) {
        Def::template c<double>(x, values);
        return true;
      }
      const auto duals = Duals(x);
      std::array<Dual, Def::m> g;
      Def::template c<Dual>(duals.data(), g.data());
      for (int i = 0; i < Def::m; ++i) {
        values[i] = g[static_cast<std::size_t>(i)].value();
        for (int j = 0; j < Def::n; ++j) {
          jacobian[i * Def::n + j] = g[static_cast<std::size_t>(i)].derivatives()(j);
        }
      }
      return true;
    }
  }

 private:
  static std::array<Dual, Def::n> Duals(const double* x) {
    std::array<Dual, Def::n> d;
    for (int j = 0; j < Def::n; ++j) d[static_cast<std::size_t>(j)] = Dual(x[j], Def::n, j);
    return d;
  }

  std::string name_;
};

template <class Def>
std::unique_ptr<HsProblem> Make(const std::string& name) {
  return std::make_unique<HsProblemOf<Def>>(name);
}

struct HsEntry {
  const char* name;
  std::unique_ptr<HsProblem> (*make)(const std::string&);
};

// Every problem, its name beside its definition, in numerical order.
constexpr HsEntry kHsProblems[] = {
    {"HS1", &Make<Hs1>},   {"HS2", &Make<Hs2>},   {"HS3", &Make<Hs3>},   {"HS4", &Make<Hs4>},
    {"HS5", &Make<Hs5>},   {"HS6", &Make<Hs6>},   {"HS7", &Make<Hs7>},   {"HS8", &Make<Hs8>},
    {"HS9", &Make<Hs9>},   {"HS10", &Make<Hs10>}, {"HS11", &Make<Hs11>}, {"HS12", &Make<Hs12>},
    {"HS13", &Make<Hs13>}, {"HS14", &Make<Hs14>}, {"HS15", &Make<Hs15>}, {"HS16", &Make<Hs16>},
    {"HS18", &Make<Hs18>}, {"HS21", &Make<Hs21>}, {"HS22", &Make<Hs22>}, {"HS23", &Make<Hs23>},
    {"HS24", &Make<Hs24>}, {"HS26", &Make<Hs26>}, {"HS28", &Make<Hs28>}, {"HS29", &Make<Hs29>},
    {"HS30", &Make<Hs30>}, {"HS31", &Make<Hs31>}, {"HS32", &Make<Hs32>}, {"HS34", &Make<Hs34>},
    {"HS35", &Make<Hs35>}, {"HS38", &Make<Hs38>}, {"HS39", &Make<Hs39>}, {"HS40", &Make<Hs40>},
    {"HS42", &Make<Hs42>}, {"HS43", &Make<Hs43>}, {"HS48", &Make<Hs48>}, {"HS49", &Make<Hs49>},
    {"HS50", &Make<Hs50>}, {"HS51", &Make<Hs51>}, {"HS52", &Make<Hs52>}, {"HS53", &Make<Hs53>},
    {"HS71", &Make<Hs71>}, {"HS76", &Make<Hs76>},
};

}  // namespace

const std::vector<std::string>& HsProblemNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const HsEntry& entry : kHsProblems) n.emplace_back(entry.name);
    return n;
  }();
  return names;
}

std::unique_ptr<HsProblem> MakeHsProblem(const std::string& name) {
  for (const HsEntry& entry : kHsProblems) {
    if (name == entry.name) return entry.make(name);
  }
  throw InputError("unknown Hock-Schittkowski problem '" + name + "'");
}

double HsObjectiveError(const HsProblem& problem, double f) {
  const double f_star = problem.f_star();
  return f_star == 0.0 ? std::abs(f) : std::abs(f - f_star) / std::abs(f_star);
}

}  // namespace suspopt

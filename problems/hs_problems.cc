#include "problems/hs_problems.h"

#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "core/error.h"

namespace suspopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt3 = std::sqrt(3.0);
const double kSqrt7 = std::sqrt(7.0);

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

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

template <class Def>
class HsProblemOf final : public HsProblem {
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, Def::n, 1>>;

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

}  // namespace

const std::vector<std::string>& HsProblemNames() {
  static const std::vector<std::string> names = {"HS6",  "HS14", "HS21", "HS24", "HS28", "HS35",
                                                 "HS38", "HS43", "HS48", "HS51", "HS71", "HS76"};
  return names;
}

std::unique_ptr<HsProblem> MakeHsProblem(const std::string& name) {
  if (name == "HS6") return std::make_unique<HsProblemOf<Hs6>>(name);
  if (name == "HS14") return std::make_unique<HsProblemOf<Hs14>>(name);
  if (name == "HS21") return std::make_unique<HsProblemOf<Hs21>>(name);
  if (name == "HS24") return std::make_unique<HsProblemOf<Hs24>>(name);
  if (name == "HS28") return std::make_unique<HsProblemOf<Hs28>>(name);
  if (name == "HS35") return std::make_unique<HsProblemOf<Hs35>>(name);
  if (name == "HS38") return std::make_unique<HsProblemOf<Hs38>>(name);
  if (name == "HS43") return std::make_unique<HsProblemOf<Hs43>>(name);
  if (name == "HS48") return std::make_unique<HsProblemOf<Hs48>>(name);
  if (name == "HS51") return std::make_unique<HsProblemOf<Hs51>>(name);
  if (name == "HS71") return std::make_unique<HsProblemOf<Hs71>>(name);
  if (name == "HS76") return std::make_unique<HsProblemOf<Hs76>>(name);
  throw InputError("unknown Hock-Schittkowski problem '" + name + "'");
}

double HsObjectiveError(const HsProblem& problem, double f) {
  const double f_star = problem.f_star();
  return f_star == 0.0 ? std::abs(f) : std::abs(f - f_star) / std::abs(f_star);
}

}  // namespace suspopt

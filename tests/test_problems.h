// Small problems with known solutions for the solver adapter tests.
#pragma once

#include <cmath>
#include <limits>

#include "core/opt/problem.h"

namespace suspopt::testing {

// Rosenbrock as least squares: r = (10 (x2 − x1²), 1 − x1), minimum 0 at (1, 1).
class RosenbrockProblem final : public Problem {
 public:
  std::string name() const override { return "rosenbrock"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(-1.2, 1.0); }
  int residual_count() const override { return 2; }
  bool has_derivatives() const override { return true; }
  bool Residuals(const double* x, double* r, double* j) const override {
    r[0] = 10.0 * (x[1] - x[0] * x[0]);
    r[1] = 1.0 - x[0];
    if (j != nullptr) {
      j[0] = -20.0 * x[0];
      j[1] = 10.0;
      j[2] = -1.0;
      j[3] = 0.0;
    }
    return true;
  }
};

// Rosenbrock with the bound x1 ≤ 0.5 (by default; or the bounds given): the minimum moves to
// (0.5, 0.25), cost ½·0.25.
class BoundedRosenbrockProblem final : public Problem {
 public:
  BoundedRosenbrockProblem() = default;
  BoundedRosenbrockProblem(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper)
      : lower_(lower), upper_(upper) {}
  std::string name() const override { return "rosenbrock_bounded"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(-1.2, 1.0); }
  int residual_count() const override { return 2; }
  bool has_derivatives() const override { return true; }
  bool Residuals(const double* x, double* r, double* j) const override {
    return inner_.Residuals(x, r, j);
  }
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }

 private:
  RosenbrockProblem inner_;
  Eigen::Vector2d lower_ = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector2d upper_ = Eigen::Vector2d(0.5, std::numeric_limits<double>::infinity());
};

// Hock–Schittkowski 71: min x1 x4 (x1 + x2 + x3) + x3, x1 x2 x3 x4 ≥ 25,
// Σ x_i² = 40, 1 ≤ x ≤ 5; f* = 17.0140173 at (1, 4.7429994, 3.8211503, 1.3794082).
class Hs071Problem final : public Problem {
 public:
  std::string name() const override { return "hs071"; }
  int parameter_count() const override { return 4; }
  Eigen::VectorXd start() const override { return Eigen::Vector4d(1.0, 5.0, 5.0, 1.0); }
  bool has_derivatives() const override { return true; }
  bool Objective(const double* x, double* f, double* g) const override {
    *f = x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2];
    if (g != nullptr) {
      g[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
      g[1] = x[0] * x[3];
      g[2] = x[0] * x[3] + 1.0;
      g[3] = x[0] * (x[0] + x[1] + x[2]);
    }
    return true;
  }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector4d::Constant(1.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector4d::Constant(5.0); }
  int constraint_count() const override { return 2; }
  Eigen::VectorXd constraint_lower() const override { return Eigen::Vector2d(25.0, 40.0); }
  Eigen::VectorXd constraint_upper() const override {
    return Eigen::Vector2d(std::numeric_limits<double>::infinity(), 40.0);
  }
  bool Constraints(const double* x, double* c, double* j) const override {
    c[0] = x[0] * x[1] * x[2] * x[3];
    c[1] = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    if (j != nullptr) {
      j[0] = x[1] * x[2] * x[3];
      j[1] = x[0] * x[2] * x[3];
      j[2] = x[0] * x[1] * x[3];
      j[3] = x[0] * x[1] * x[2];
      for (int i = 0; i < 4; ++i) j[4 + i] = 2.0 * x[i];
    }
    return true;
  }
};

// A least-squares problem whose residuals cannot be evaluated anywhere.
class FailingProblem final : public Problem {
 public:
  std::string name() const override { return "failing"; }
  int parameter_count() const override { return 2; }
  Eigen::VectorXd start() const override { return Eigen::Vector2d(1.0, 1.0); }
  int residual_count() const override { return 2; }
  bool has_derivatives() const override { return true; }
  bool Residuals(const double*, double* r, double*) const override {
    r[0] = r[1] = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
};

}  // namespace suspopt::testing

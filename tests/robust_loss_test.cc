#include "problems/robust_loss.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.h"

namespace suspopt {
namespace {

// ρ(s) after its definition, for the check r̃² = ρ(r²).
double Rho(const RobustLoss& loss, double s) {
  const double a = loss.scale;
  switch (loss.kind) {
    case RobustLoss::Kind::kNone:
      return s;
    case RobustLoss::Kind::kHuber:
      return s <= a * a ? s : 2.0 * a * std::sqrt(s) - a * a;
    case RobustLoss::Kind::kCauchy:
      return a * a * std::log(1.0 + s / (a * a));
  }
  return s;
}

// For every loss and scale, at residuals from tiny to gross of both signs: r̃² = ρ(r²) to
// rounding, r̃ keeps the sign of r, and dr̃/dr agrees with central differences (h = 1e-6 r,
// away from Huber's kink at |r| = a where r̃ has no second derivative; 1e-7 relative).
TEST(RobustLossTest, TransformedResidualSquaresToTheLossAndItsDerivativeIsExact) {
  for (const auto kind :
       {RobustLoss::Kind::kNone, RobustLoss::Kind::kHuber, RobustLoss::Kind::kCauchy}) {
    for (const double a : {0.1, 1.0, 3.0}) {
      const RobustLoss loss{kind, a};
      for (const double r : {-50.0, -2.0, -0.7, -1e-9, 1e-9, 0.05, 0.9, 1.7, 8.0, 1e3}) {
        double derivative = 0.0;
        const double t = loss.Apply(r, &derivative);
        EXPECT_NEAR(t * t, Rho(loss, r * r), 1e-13 * std::max(1.0, r * r))
            << ToString(kind) << " a=" << a << " r=" << r;
        EXPECT_EQ(std::signbit(t), std::signbit(r));
        if (std::abs(std::abs(r) - a) < 1e-3 * a) continue;
        const double h = 1e-6 * std::abs(r);
        double ignored = 0.0;
        const double difference =
            (loss.Apply(r + h, &ignored) - loss.Apply(r - h, &ignored)) / (2 * h);
        EXPECT_NEAR(derivative, difference, 1e-7 * std::max(1.0, std::abs(derivative)))
            << ToString(kind) << " a=" << a << " r=" << r;
      }
    }
  }
}

// The losses do what they are for: a residual of 100 a costs 100² a² plainly, 199 a² with Huber
// and a² log(1 + 100²) ≈ 9.2 a² with Cauchy; zero stays zero with derivative 1.
TEST(RobustLossTest, GrossResidualsCostLess) {
  double derivative = 0.0;
  EXPECT_DOUBLE_EQ(std::pow(RobustLoss{RobustLoss::Kind::kNone, 2.0}.Apply(200.0, &derivative), 2),
                   40000.0);
  EXPECT_DOUBLE_EQ(std::pow(RobustLoss{RobustLoss::Kind::kHuber, 2.0}.Apply(200.0, &derivative), 2),
                   796.0);
  EXPECT_NEAR(std::pow(RobustLoss{RobustLoss::Kind::kCauchy, 2.0}.Apply(200.0, &derivative), 2),
              4.0 * std::log(1.0 + 1e4), 1e-12);
  for (const auto kind : {RobustLoss::Kind::kHuber, RobustLoss::Kind::kCauchy}) {
    EXPECT_EQ((RobustLoss{kind, 1.0}.Apply(0.0, &derivative)), 0.0);
    EXPECT_EQ(derivative, 1.0);
  }
}

TEST(RobustLossTest, NamesRoundTripAndUnknownNamesAreInputErrors) {
  for (const auto kind :
       {RobustLoss::Kind::kNone, RobustLoss::Kind::kHuber, RobustLoss::Kind::kCauchy}) {
    EXPECT_EQ(ParseRobustLossKind(ToString(kind)), kind);
  }
  EXPECT_EQ(RobustLossNames(), (std::vector<std::string>{"none", "huber", "cauchy"}));
  for (const std::string& name : RobustLossNames()) {
    EXPECT_EQ(ToString(ParseRobustLossKind(name)), name);
  }
  EXPECT_THROW(ParseRobustLossKind("tukey"), InputError);
  EXPECT_THROW(ParseRobustLossKind(""), InputError);
}

}  // namespace
}  // namespace suspopt

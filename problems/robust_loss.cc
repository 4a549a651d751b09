#include "problems/robust_loss.h"

#include <cmath>

#include "core/common/error.h"

namespace suspopt {

double RobustLoss::Apply(double r, double* derivative) const {
  const double a = scale;
  const double magnitude = std::abs(r);
  const double sign = r < 0.0 ? -1.0 : 1.0;
  switch (kind) {
    case Kind::kNone:
      break;
    case Kind::kHuber:
      if (magnitude > a) {
        // r̃² = 2a|r| − a²; dr̃/dr = a / |r̃|.
        const double root = std::sqrt(2.0 * a * magnitude - a * a);
        *derivative = a / root;
        return sign * root;
      }
      break;
    case Kind::kCauchy: {
      // r̃² = a² log(1 + r²/a²); dr̃/dr = |r| / ((1 + r²/a²) |r̃|), 1 at r = 0.
      const double t = r / a;
      if (t == 0.0) break;
      const double root = a * std::sqrt(std::log1p(t * t));
      *derivative = magnitude / ((1.0 + t * t) * root);
      return sign * root;
    }
  }
  *derivative = 1.0;
  return r;
}

std::string_view ToString(RobustLoss::Kind kind) {
  switch (kind) {
    case RobustLoss::Kind::kNone:
      return "none";
    case RobustLoss::Kind::kHuber:
      return "huber";
    case RobustLoss::Kind::kCauchy:
      return "cauchy";
  }
  return "none";
}

namespace {
constexpr RobustLoss::Kind kKinds[] = {RobustLoss::Kind::kNone, RobustLoss::Kind::kHuber,
                                       RobustLoss::Kind::kCauchy};
}  // namespace

std::vector<std::string> RobustLossNames() {
  std::vector<std::string> names;
  for (const auto kind : kKinds) names.emplace_back(ToString(kind));
  return names;
}

RobustLoss::Kind ParseRobustLossKind(std::string_view name) {
  for (const auto kind : kKinds) {
    if (ToString(kind) == name) return kind;
  }
  throw InputError("unknown loss '" + std::string(name) + "' (expected none, huber or cauchy)",
                   "loss");
}

}  // namespace suspopt

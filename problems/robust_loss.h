// Robust losses for least-squares problems fitted to measured curves: the cost of a residual r is
// ½ ρ(r²) instead of ½ r², so that gross outliers pull less. Applied as a change of residual,
// r̃ = sign(r) √ρ(r²), whose square is ρ(r²) exactly: every least-squares solver (Ceres, Ipopt,
// NLopt) then minimises the robust cost with its own method, and the gradient is exact.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"

namespace suspopt {

struct RobustLoss {
  enum class Kind {
    kNone,    // ρ(s) = s
    kHuber,   // ρ(s) = s for s ≤ a², 2a√s − a² beyond: linear growth past the scale a
    kCauchy,  // ρ(s) = a² log(1 + s/a²): logarithmic growth
  };
  Kind kind = Kind::kNone;
  double scale = 1.0;  // a: residuals below it count as with no loss (in residual units)

  // r̃ for residual r, and dr̃/dr in *derivative (the chain rule's factor for the Jacobian row).
  double Apply(double r, double* derivative) const;
};

// "none", "huber", "cauchy".
std::string_view ToString(RobustLoss::Kind kind);
std::vector<std::string> RobustLossNames();
// The kind named `name`; throws InputError (key "loss") "unknown loss 'NAME' (expected none,
// huber or cauchy)" for any other name.
RobustLoss::Kind ParseRobustLossKind(std::string_view name);

}  // namespace suspopt

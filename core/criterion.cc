#include "core/criterion.h"

namespace suspopt {
namespace {

constexpr Criterion kPaperCriteria[] = {
    {"track", "dE_mm", "mm", 1.0},
    {"wheelbase", "dL_mm", "mm", 1.0},
    {"toe", "d_toe_deg", "deg", 0.1},
    {"camber", "d_camber_deg", "deg", 0.1},
};

}  // namespace

std::span<const Criterion> PaperCriteria() { return kPaperCriteria; }

const Criterion* FindCriterion(std::string_view name) {
  for (const Criterion& c : kPaperCriteria) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace suspopt

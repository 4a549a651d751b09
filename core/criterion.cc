#include "core/criterion.h"

namespace suspopt {
namespace {

constexpr Criterion kPaperCriteria[] = {
    {"track", "d_track_mm", "mm", 1.0},
    {"wheelbase", "d_wheelbase_mm", "mm", 1.0},
    {"toe", "d_toe_deg", "deg", 0.1},
    {"camber", "d_camber_deg", "deg", 0.1},
};

constexpr Criterion kSteeringCriteria[] = {
    {"caster", "caster_deg", "deg", 0.1, true},
    {"kpi", "kpi_deg", "deg", 0.1, true},
    {"scrub_radius", "scrub_radius_mm", "mm", 1.0, true},
};

}  // namespace

std::span<const Criterion> PaperCriteria() { return kPaperCriteria; }
std::span<const Criterion> SteeringCriteria() { return kSteeringCriteria; }

std::vector<double> CriterionCurve(const Criterion& criterion, const ChannelTable& table,
                                   std::size_t design_row) {
  std::vector<double> curve = table.column(criterion.channel);
  if (criterion.from_design && !curve.empty()) {
    const double at_design = curve.at(design_row);
    for (double& v : curve) v -= at_design;
  }
  return curve;
}

const Criterion* FindCriterion(std::string_view name) {
  for (const auto list : {PaperCriteria(), SteeringCriteria()}) {
    for (const Criterion& c : list) {
      if (c.name == name) return &c;
    }
  }
  return nullptr;
}

std::string CriterionNameList() {
  std::string names;
  for (const auto list : {PaperCriteria(), SteeringCriteria()}) {
    for (const Criterion& c : list) names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  return names;
}

}  // namespace suspopt

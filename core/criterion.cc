#include "core/criterion.h"

namespace suspopt {
namespace {

constexpr Criterion kPaperCriteria[] = {
    {.name = "track",
     .channel = "d_track_mm",
     .unit = "mm",
     .tolerance = 1.0,
     .sign = "+ = the contact point moves outboard"},
    {.name = "wheelbase",
     .channel = "d_wheelbase_mm",
     .unit = "mm",
     .tolerance = 1.0,
     .sign = "+ = the contact point moves forward"},
    {.name = "toe",
     .channel = "d_toe_deg",
     .unit = "deg",
     .tolerance = 0.1,
     .sign = "+ = more toe-in"},
    {.name = "camber",
     .channel = "d_camber_deg",
     .unit = "deg",
     .tolerance = 0.1,
     .sign = "+ = the top of the wheel leans further outboard"},
};

constexpr Criterion kSteeringCriteria[] = {
    {.name = "caster",
     .channel = "caster_deg",
     .unit = "deg",
     .tolerance = 0.1,
     .from_design = true,
     .sign = "+ = the top of the steering axis leans further rearward"},
    {.name = "kpi",
     .channel = "kpi_deg",
     .unit = "deg",
     .tolerance = 0.1,
     .from_design = true,
     .sign = "+ = the top of the steering axis leans further inboard"},
    {.name = "scrub_radius",
     .channel = "scrub_radius_mm",
     .unit = "mm",
     .tolerance = 1.0,
     .from_design = true,
     .sign = "+ = the axis meets the ground further inboard of K"},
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

#include "core/kinematics/criterion.h"

#include <cmath>
#include <stdexcept>

#include "core/common/names.h"
#include "core/kinematics/mechanism_description.h"

namespace suspopt {

CriterionRegistry& CriterionRegistry::Global() {
  static CriterionRegistry* registry = [] {
    auto* r = new CriterionRegistry;
    const CriterionGroup paper = CriterionGroup::kPaper, steering = CriterionGroup::kSteering;
    r->Add({.name = "track",
            .channel = "d_track_mm",
            .tolerance = 1.0,
            .sign = "+ = the contact point moves outboard",
            .group = paper});
    r->Add({.name = "wheelbase",
            .channel = "d_wheelbase_mm",
            .tolerance = 1.0,
            .sign = "+ = the contact point moves forward",
            .group = paper});
    r->Add({.name = "toe",
            .channel = "d_toe_deg",
            .tolerance = 0.1,
            .sign = "+ = more toe-in",
            .group = paper});
    r->Add({.name = "camber",
            .channel = "d_camber_deg",
            .tolerance = 0.1,
            .sign = "+ = the top of the wheel leans further outboard",
            .group = paper});
    r->Add({.name = "caster",
            .channel = "caster_deg",
            .tolerance = 0.1,
            .from_design = true,
            .sign = "+ = the top of the steering axis leans further rearward",
            .group = steering});
    r->Add({.name = "kpi",
            .channel = "kpi_deg",
            .tolerance = 0.1,
            .from_design = true,
            .sign = "+ = the top of the steering axis leans further inboard",
            .group = steering});
    r->Add({.name = "scrub_radius",
            .channel = "scrub_radius_mm",
            .tolerance = 1.0,
            .from_design = true,
            .sign = "+ = the axis meets the ground further inboard of K",
            .group = steering});
    return r;
  }();
  return *registry;
}

void CriterionRegistry::Add(const CriterionEntry& entry) {
  if (const std::string problem = PartNameProblem(entry.name); !problem.empty()) {
    throw std::invalid_argument("criterion: " + problem);
  }
  const Channel* channel = FindChannel(entry.channel);
  if (channel == nullptr || channel->kind != Channel::Kind::kValue) {
    throw std::invalid_argument("criterion " + Quoted(entry.name) + ": " + Quoted(entry.channel) +
                                " is not a value channel of the kinematic analysis");
  }
  if (!entry.unit.empty() && entry.unit != channel->unit) {
    throw std::invalid_argument("criterion " + Quoted(entry.name) + ": unit " + Quoted(entry.unit) +
                                " where its channel " + entry.channel + " is in " +
                                std::string(channel->unit));
  }
  if (!(entry.tolerance > 0.0 && std::isfinite(entry.tolerance))) {
    throw std::invalid_argument("criterion " + Quoted(entry.name) + ": tolerance not positive");
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Owned& o : entries_) {
    if (o.entry.name == entry.name) {
      throw std::invalid_argument("criterion " + Quoted(entry.name) + " is registered twice");
    }
  }
  Owned& o = entries_.emplace_back(Owned{entry, {}});
  o.entry.unit = channel->unit;
  o.view = {.name = o.entry.name,
            .channel = o.entry.channel,
            .unit = o.entry.unit,
            .tolerance = o.entry.tolerance,
            .from_design = o.entry.from_design,
            .sign = o.entry.sign,
            .group = o.entry.group};
}

const Criterion* CriterionRegistry::Find(std::string_view name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Owned& o : entries_) {
    if (o.entry.name == name) return &o.view;
  }
  return nullptr;
}

std::vector<Criterion> CriterionRegistry::All() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<Criterion> all;
  for (const Owned& o : entries_) all.push_back(o.view);
  return all;
}

std::vector<Criterion> CriterionRegistry::Group(CriterionGroup group) const {
  std::vector<Criterion> of_group;
  for (const Criterion& c : All()) {
    if (c.group == group) of_group.push_back(c);
  }
  return of_group;
}

std::vector<Criterion> PaperCriteria() {
  return CriterionRegistry::Global().Group(CriterionGroup::kPaper);
}
std::vector<std::pair<std::string, double>> PaperScales(double q) {
  std::vector<std::pair<std::string, double>> scales;
  for (const Criterion& c : PaperCriteria()) scales.emplace_back(c.name, q);
  return scales;
}
std::vector<Criterion> SteeringCriteria() {
  return CriterionRegistry::Global().Group(CriterionGroup::kSteering);
}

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
  return CriterionRegistry::Global().Find(name);
}

std::string CriterionNameList() {
  std::string names;
  for (const Criterion& c : CriterionRegistry::Global().All()) {
    names += (names.empty() ? "" : ", ") + std::string(c.name);
  }
  return names;
}

}  // namespace suspopt

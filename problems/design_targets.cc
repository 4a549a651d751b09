#include "problems/design_targets.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/csv_table.h"
#include "core/kinematics/channel.h"

namespace suspopt {
namespace {

// The position of `criterion` in the report order: the registry's.
std::size_t OrderOf(std::string_view criterion) {
  const std::vector<Criterion> all = CriterionRegistry::Global().All();
  std::size_t k = 0;
  while (k < all.size() && all[k].name != criterion) ++k;
  return k;
}

}  // namespace

namespace {

// q × the initial variation of each criterion.
std::vector<CriterionTarget> ScaledTargets(const Mechanism& mechanism,
                                           const std::vector<std::pair<Criterion, double>>& scales,
                                           const NewtonOptions& newton) {
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel));
  RunSweep(mechanism, newton, sweep);
  if (!sweep.complete()) {
    throw InputError(mechanism.name() + ": the initial mechanism cannot be analysed over its " +
                     "travel: " + sweep.Describe());
  }
  std::vector<CriterionTarget> targets;
  for (const auto& [criterion, q] : scales) {
    const Channel* channel = FindChannel(criterion.channel);
    if (const std::string why = WhyNotApplicable(mechanism, *channel); !why.empty()) {
      throw InputError(mechanism.name() + ": criterion " + std::string(criterion.name) + ": " + why,
                       "synthesis.scale." + std::string(criterion.name));
    }
    targets.push_back({criterion, {}, 1.0});
  }
  const std::vector<std::vector<double>> curves = CriterionCurvesOf(mechanism, sweep, targets);
  for (std::size_t c = 0; c < targets.size(); ++c) {
    for (const double v : curves[c]) targets[c].target.push_back(scales[c].second * v);
  }
  return targets;
}

}  // namespace

std::vector<CriterionTarget> TargetsFromScale(const Mechanism& mechanism,
                                              const ScaleCoefficients& q,
                                              const NewtonOptions& newton) {
  std::vector<std::pair<Criterion, double>> scales;
  for (const Criterion& c : PaperCriteria()) scales.emplace_back(c, q.Of(c.name));
  if (!q.steering.empty()) scales.emplace_back(*FindCriterion(q.steering), q.q_steering);
  return ScaledTargets(mechanism, scales, newton);
}

std::vector<CriterionTarget> HeldTargets(const Mechanism& mechanism,
                                         const std::vector<Criterion>& criteria,
                                         const NewtonOptions& newton) {
  std::vector<std::pair<Criterion, double>> scales;
  for (const Criterion& c : criteria) scales.emplace_back(c, 1.0);
  return ScaledTargets(mechanism, scales, newton);
}

std::vector<CriterionTarget> TargetsFromSynthesis(const Mechanism& mechanism,
                                                  const SynthesisDescription& synthesis,
                                                  const NewtonOptions& newton) {
  std::vector<std::pair<Criterion, double>> scales;
  for (const auto& [name, q] : synthesis.scales) scales.emplace_back(*FindCriterion(name), q);
  return ScaledTargets(mechanism, scales, newton);
}

std::vector<CriterionTarget> TargetsFromGradients(
    const Mechanism& mechanism, const std::vector<std::pair<Criterion, double>>& rates) {
  const TravelGrid grid = TravelGrid::FromRange(mechanism.description().travel);
  std::vector<CriterionTarget> targets;
  for (const auto& [criterion, rate] : rates) {
    const Channel* channel = FindChannel(criterion.channel);
    if (const std::string why = WhyNotApplicable(mechanism, *channel); !why.empty()) {
      throw InputError(mechanism.name() + ": gradient target for " + std::string(criterion.name) +
                       ": " + why);
    }
    CriterionTarget target{criterion, {}, 1.0};
    for (const double s : grid.travel) target.target.push_back(rate * s);
    targets.push_back(std::move(target));
  }
  return targets;
}

std::vector<CriterionTarget> ReplaceTargets(std::vector<CriterionTarget> targets,
                                            const std::vector<CriterionTarget>& replacements) {
  for (const CriterionTarget& r : replacements) {
    const auto same = std::find_if(targets.begin(), targets.end(), [&](const CriterionTarget& t) {
      return t.criterion.name == r.criterion.name;
    });
    if (same == targets.end()) {
      targets.push_back(r);
    } else {
      *same = r;
    }
  }
  return targets;
}

namespace {

// Refuses a column that is a target's but for case or spacing: it would be ignored without a
// word.
void CheckColumnNames(const CsvTable& curves) {
  const std::string& file = curves.path;
  const auto folded = [](std::string_view name) {
    std::string out;
    for (const char c : name) {
      if (c != ' ' && c != '_' && c != '-')
        out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return out;
  };
  std::vector<std::string> known = {"travel_mm"};
  for (const Criterion& criterion : CriterionRegistry::Global().All()) {
    known.emplace_back(criterion.channel);
  }
  for (const std::string& name : curves.names) {
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    for (const std::string& k : known) {
      if (folded(name) == folded(k)) {
        throw InputError(file + ":1: " + Quoted(name) +
                         " is not a column suspopt reads; did you mean " + k +
                         "? (names are case-sensitive)");
      }
    }
  }
}

// Refuses curves without travel_mm, without a criterion column, or whose travel is not the
// mechanism's grid (to 1e-6 mm).
void CheckTravelColumn(const Mechanism& mechanism, const CsvTable& curves) {
  const std::string& file = curves.path;
  const std::vector<double>* travel = curves.Find("travel_mm");
  if (travel == nullptr) {
    throw InputError(file + ": no travel_mm column (the targets are curves with the columns of " +
                     "analyze --out)");
  }
  std::string expected;
  bool any = false;
  for (const Criterion& criterion : CriterionRegistry::Global().All()) {
    expected += (expected.empty() ? "" : ", ") + std::string(criterion.channel);
    any = any || curves.Find(criterion.channel) != nullptr;
  }
  if (!any) throw InputError(file + ": no criterion column: expected one or more of " + expected);
  const TravelGrid grid = TravelGrid::FromRange(mechanism.description().travel);
  const auto& range = mechanism.description().travel;
  std::ostringstream grid_text;
  grid_text << "the travel grid of " << mechanism.name() << " (" << range.from << " to " << range.to
            << " mm, step " << range.step << ")";
  if (curves.rows() != grid.size()) {
    throw InputError(file + ": " + std::to_string(curves.rows()) + " rows where " +
                     grid_text.str() + " has " + std::to_string(grid.size()) + " positions");
  }
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!(std::abs((*travel)[i] - grid.travel[i]) <= 1e-6)) {
      std::ostringstream message;
      message << file << ":" << curves.lines[i] << ": travel_mm: " << (*travel)[i] << " where "
              << grid_text.str() << " has " << grid.travel[i];
      throw InputError(message.str());
    }
  }
}

}  // namespace

std::vector<CriterionTarget> TargetsFromCurves(const Mechanism& mechanism, const CsvTable& curves) {
  const std::string& file = curves.path;
  CheckColumnNames(curves);
  CheckTravelColumn(mechanism, curves);
  std::vector<CriterionTarget> targets;
  for (const Criterion& criterion : CriterionRegistry::Global().All()) {
    const std::vector<double>* column = curves.Find(criterion.channel);
    if (column == nullptr) continue;
    const std::string where = std::string(criterion.channel) + ": ";
    if (const std::string why = WhyNotApplicable(mechanism, *FindChannel(criterion.channel));
        !why.empty()) {
      throw InputError(file + ": " + where + "not a target for " + mechanism.name() + ": " + why);
    }
    const bool angle = criterion.unit == std::string_view("deg");
    const double limit = angle ? limits::kMaxAngleDeg : limits::kMaxCoordinateMm;
    for (std::size_t i = 0; i < column->size(); ++i) {
      const double value = (*column)[i];
      if (!std::isfinite(value) || std::abs(value) > limit) {
        std::ostringstream message;
        message << file << ":" << curves.lines[i] << ": " << where << value;
        if (!std::isfinite(value)) {
          message << " is not a finite target";
        } else {
          message << " is beyond the plausible limit of ±" << limit << " " << criterion.unit;
        }
        throw InputError(message.str());
      }
    }
    targets.push_back({criterion, *column, 1.0, criterion.from_design});
  }
  return targets;
}

bool DesignTargets::IsHeld(std::string_view criterion) const {
  return std::find(held.begin(), held.end(), criterion) != held.end();
}

DesignTargets MakeDesignTargets(const Mechanism& mechanism, const TargetRequest& request,
                                const std::string& mechanism_path) {
  const auto& synthesis = mechanism.description().synthesis;
  if (!synthesis && request.curves_csv.empty() && request.gradients.empty()) {
    throw InputError(mechanism_path +
                     ": no synthesis block: the scale coefficients (or --targets or --gradient) "
                     "are needed");
  }
  DesignTargets result;
  std::vector<CriterionTarget> base;
  if (!request.curves_csv.empty()) {
    base = TargetsFromCurves(mechanism, ReadCsvTable(request.curves_csv));
    result.source = request.curves_csv;
  } else if (synthesis) {
    base = TargetsFromSynthesis(mechanism, *synthesis);
    result.source = "the synthesis block's scaled curves";
  } else {
    result.source = "gradients only";
  }
  result.targets =
      ReplaceTargets(std::move(base), TargetsFromGradients(mechanism, request.gradients));
  const auto targeted = [&](std::string_view name) {
    return std::any_of(result.targets.begin(), result.targets.end(),
                       [&](const CriterionTarget& t) { return t.criterion.name == name; });
  };
  // The criteria a design is judged by: the paper's four and the block's steering ones.
  std::vector<Criterion> judged = PaperCriteria();
  if (synthesis) {
    for (const auto& [name, q] : synthesis->scales) {
      const Criterion& c = *FindCriterion(name);
      if (c.group != CriterionGroup::kPaper) judged.push_back(c);
    }
  }
  for (const std::string& name : request.free) {
    if (FindCriterion(name) == nullptr) {
      throw SpecError(
          "TargetRequest", "free",
          "unknown criterion " + Quoted(name) + " (known: " + CriterionNameList() + ")");
    }
    const bool would_be_held =
        !targeted(name) && std::any_of(judged.begin(), judged.end(),
                                       [&](const Criterion& c) { return c.name == name; });
    if (!would_be_held) {
      throw SpecError(
          "TargetRequest", "free",
          name + " is not held (" +
              (targeted(name) ? "it is a target" : "it is not a criterion of this run") + ")");
    }
  }
  std::vector<Criterion> hold;
  for (const Criterion& c : judged) {
    if (request.hold_untargeted && !targeted(c.name) &&
        std::find(request.free.begin(), request.free.end(), c.name) == request.free.end()) {
      hold.push_back(c);
      result.held.emplace_back(c.name);
    }
  }
  for (CriterionTarget& t : HeldTargets(mechanism, hold)) result.targets.push_back(std::move(t));
  std::stable_sort(result.targets.begin(), result.targets.end(),
                   [](const CriterionTarget& a, const CriterionTarget& b) {
                     return OrderOf(a.criterion.name) < OrderOf(b.criterion.name);
                   });
  return result;
}

}  // namespace suspopt

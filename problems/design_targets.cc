#include "problems/design_targets.h"

#include <algorithm>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/csv_table.h"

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
      throw UsageError("--free: unknown criterion " + Quoted(name) +
                       " (known: " + CriterionNameList() + ")");
    }
    const bool would_be_held =
        !targeted(name) && std::any_of(judged.begin(), judged.end(),
                                       [&](const Criterion& c) { return c.name == name; });
    if (!would_be_held) {
      throw UsageError("--free: " + name + " is not held (" +
                       (targeted(name) ? "it is a target" : "it is not a criterion of this run") +
                       ")");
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

#include "benchmarks/data_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace suspopt::bench {

const char* ToString(ProfileCost cost) {
  return cost == ProfileCost::kSimplexGradients ? "simplex-gradients" : "evaluations";
}

std::vector<DataProfileCurve> DataProfiles(const std::vector<RunRecord>& runs, ProfileCost cost,
                                           const std::vector<double>& taus) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::string> solvers;
  std::map<std::string, std::vector<const RunRecord*>> by_case;
  for (const RunRecord& r : runs) {
    if (r.status == "unsupported") continue;
    if (std::find(solvers.begin(), solvers.end(), r.solver) == solvers.end()) {
      solvers.push_back(r.solver);
    }
    by_case[r.problem + "/" + r.start].push_back(&r);
  }
  std::vector<DataProfileCurve> curves;
  for (double tau : taus) {
    for (const std::string& s : solvers) curves.push_back({s, tau, {}});
  }
  bool any_history = false;
  for (const auto& [id, case_runs] : by_case) {
    double f0 = std::numeric_limits<double>::quiet_NaN();
    double best = kInf;
    int n = 0;
    for (const RunRecord* r : case_runs) {
      if (r->history.empty() || !std::isfinite(r->initial_cost)) continue;
      f0 = r->initial_cost;
      n = r->parameters;
      best = std::min(best, r->history.back().best_cost);
    }
    if (!std::isfinite(f0) || !std::isfinite(best) || !(f0 - best > 0.0)) continue;
    any_history = true;
    for (DataProfileCurve& curve : curves) {
      double needed = kInf;
      for (const RunRecord* r : case_runs) {
        if (r->solver != curve.solver) continue;
        for (const HistoryPoint& p : r->history) {
          if (f0 - p.best_cost >= (1.0 - curve.tau) * (f0 - best)) {
            needed =
                cost == ProfileCost::kEvaluations
                    ? static_cast<double>(p.evaluation)
                    : (p.evaluation + static_cast<double>(n) * p.derivative_evaluations) / (n + 1);
            break;
          }
        }
      }
      curve.costs.push_back(needed);
    }
  }
  if (!any_history) return {};
  for (DataProfileCurve& c : curves) std::sort(c.costs.begin(), c.costs.end());
  return curves;
}

}  // namespace suspopt::bench

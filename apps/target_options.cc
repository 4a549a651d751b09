#include "apps/target_options.h"

#include <cmath>
#include <cstdlib>

#include "core/csv_table.h"
#include "core/error.h"

namespace suspopt::cli {

void AddTargetOptions(CLI::App* cmd, std::string* curves_csv, std::vector<std::string>* gradients) {
  cmd->add_option("--targets", *curves_csv,
                  "Fit these curves (CSV with the columns of analyze --out: travel_mm and any of "
                  "dE_mm, dL_mm, d_toe_deg, d_camber_deg, caster_deg, kpi_deg, scrub_radius_mm) "
                  "instead of the synthesis block's scaled ones");
  cmd->add_option("--gradient", *gradients,
                  "CRITERION=RATE,...: target a constant rate of change over the travel, the "
                  "variation RATE x travel (e.g. camber=-0.02 for a camber gain of -0.02 deg/mm, "
                  "toe=0 for no bump steer); replaces that criterion's other target")
      ->delimiter(',');
}

std::optional<std::pair<Criterion, double>> ParseCriterionValue(const std::string& item) {
  const std::size_t equals = item.find('=');
  if (equals == std::string::npos) return std::nullopt;
  const Criterion* criterion = FindCriterion(item.substr(0, equals));
  const std::string number = item.substr(equals + 1);
  char* end = nullptr;
  const double value = std::strtod(number.c_str(), &end);
  if (criterion == nullptr || number.empty() || end != number.c_str() + number.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return std::make_pair(*criterion, value);
}

std::vector<std::pair<Criterion, double>> ParseGradients(const std::vector<std::string>& items) {
  std::vector<std::pair<Criterion, double>> gradients;
  for (const std::string& item : items) {
    const std::optional<std::pair<Criterion, double>> rate = ParseCriterionValue(item);
    if (!rate || std::abs(rate->second) > 1e3) {
      throw UsageError(
          "--gradient: expected CRITERION=RATE with a criterion of track, wheelbase, toe, "
          "camber, caster, kpi, scrub_radius and a finite rate per mm of travel (|rate| <= "
          "1000), got '" +
          item + "'");
    }
    gradients.push_back(*rate);
  }
  return gradients;
}

std::vector<CriterionTarget> RunTargets(const Mechanism& mechanism, const std::string& curves_csv,
                                        const std::vector<std::pair<Criterion, double>>& gradients,
                                        const std::string& mechanism_path) {
  const auto& synthesis = mechanism.description().synthesis;
  if (!synthesis && curves_csv.empty() && gradients.empty()) {
    throw InputError(mechanism_path +
                     ": no synthesis block: the scale coefficients (or --targets or --gradient) "
                     "are needed");
  }
  std::vector<CriterionTarget> base;
  if (!curves_csv.empty()) {
    base = TargetsFromCurves(mechanism, ReadCsvTable(curves_csv));
  } else if (synthesis) {
    base = TargetsFromSynthesis(mechanism, *synthesis);
  }
  return ReplaceTargets(std::move(base), TargetsFromGradients(mechanism, gradients));
}

}  // namespace suspopt::cli

#include "apps/target_options.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <string_view>

#include "apps/option_checks.h"
#include "core/csv_table.h"
#include "core/error.h"
#include "core/names.h"

namespace suspopt::cli {

void AddTargetOptions(CLI::App* cmd, std::string* curves_csv, std::vector<std::string>* gradients) {
  cmd->add_option("--targets", *curves_csv,
                  "Fit these curves (CSV with the columns of analyze --out: travel_mm and any of "
                  "dE_mm, dL_mm, d_toe_deg, d_camber_deg, caster_deg, kpi_deg, scrub_radius_mm) "
                  "instead of the synthesis block's scaled ones");
  AddListOption(cmd, "--gradient", gradients,
                "CRITERION=RATE,...: target a constant rate of change over the travel, the "
                "variation RATE x travel (e.g. camber=-0.02 for a camber gain of -0.02 deg/mm, "
                "toe=0 for no bump steer); replaces that criterion's other target");
}

std::optional<std::pair<Criterion, double>> ParseCriterionValue(const std::string& item) {
  const std::size_t equals = item.find('=');
  if (equals == std::string::npos) return std::nullopt;
  const Criterion* criterion = FindCriterion(item.substr(0, equals));
  const std::string_view number = std::string_view(item).substr(equals + 1);
  // from_chars: decimal only (strtod would take hexadecimal and the locale's separators).
  double value = 0.0;
  const auto [end, status] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (criterion == nullptr || number.empty() || status != std::errc() ||
      end != number.data() + number.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return std::make_pair(*criterion, value);
}

std::vector<std::pair<Criterion, double>> ParseCriterionValues(
    const std::string& option, const std::vector<std::string>& items, const std::string& expected,
    const std::function<bool(double)>& plausible) {
  std::vector<std::pair<Criterion, double>> values;
  for (const std::string& item : items) {
    const std::optional<std::pair<Criterion, double>> value = ParseCriterionValue(item);
    if (!value || !plausible(value->second)) {
      throw UsageError(option + ": expected " + expected + ", got " + Quoted(item));
    }
    for (const auto& [criterion, _] : values) {
      if (criterion.name == value->first.name) {
        throw UsageError(option + ": " + std::string(criterion.name) + " given twice");
      }
    }
    values.push_back(*value);
  }
  return values;
}

std::vector<std::pair<Criterion, double>> ParseGradients(const std::vector<std::string>& items) {
  return ParseCriterionValues("--gradient", items,
                              "CRITERION=RATE with a criterion of " + CriterionNameList() +
                                  " and a decimal rate per mm of travel with |rate| <= 1000",
                              [](double rate) { return std::abs(rate) <= 1e3; });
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

#include "apps/target_options.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string_view>

#include "apps/option_checks.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/names.h"
#include "core/io/csv_table.h"

namespace suspopt::cli {

void AddTargetOptions(CLI::App* cmd, TargetOptions* options) {
  cmd->add_option("--targets", options->curves_csv,
                  "Fit these curves (CSV with the columns of analyze --out: travel_mm and any of "
                  "d_track_mm, d_wheelbase_mm, d_toe_deg, d_camber_deg, caster_deg, kpi_deg, "
                  "scrub_radius_mm) instead of the synthesis block's scaled ones");
  AddListOption(cmd, "--gradient", &options->gradients,
                "CRITERION=RATE,...: target a constant rate of change over the travel, the "
                "variation RATE x travel (e.g. camber=-0.02 for a camber gain of -0.02 deg/mm, "
                "toe=0 for no bump steer); replaces that criterion's other target. Criteria: " +
                    CriterionNameList());
  AddListOption(cmd, "--free", &options->free,
                "CRITERION,...: do not hold these at their initial curves (by default every "
                "criterion of the paper's four and of the synthesis block that nothing targets "
                "is held there)");
}

std::optional<std::pair<Criterion, double>> ParseCriterionValue(const std::string& item) {
  const std::size_t equals = item.find('=');
  if (equals == std::string::npos) return std::nullopt;
  const Criterion* criterion = FindCriterion(item.substr(0, equals));
  double value = 0.0;
  if (criterion == nullptr || !ParseDecimal(std::string_view(item).substr(equals + 1), &value)) {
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

// Where the envelopes in force come from, for the table and the report.
TargetRequest ParseTargetOptions(const TargetOptions& options) {
  return {.curves_csv = options.curves_csv,
          .gradients = ParseGradients(options.gradients),
          .free = options.free};
}

}  // namespace suspopt::cli

#include "apps/constraint_options.h"

#include <string_view>

#include "apps/option_checks.h"
#include "apps/target_options.h"
#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::cli {
namespace {

// MIN:MAX in mm with 0 <= MIN < MAX.
std::pair<double, double> ParseLinkLength(const std::string& text) {
  std::pair<double, double> range;
  const std::size_t colon = text.find(':');
  const std::string_view view = text;
  const bool ok = colon != std::string::npos && ParseDecimal(view.substr(0, colon), &range.first) &&
                  ParseDecimal(view.substr(colon + 1), &range.second);
  if (!ok || range.first < 0.0 || range.first >= range.second) {
    throw UsageError("--link-length: expected MIN:MAX in mm with 0 <= MIN < MAX, got " +
                     Quoted(text));
  }
  return range;
}

}  // namespace

void AddConstraintOptions(CLI::App* cmd, ConstraintOptions* options) {
  cmd->add_option(
         "--min-joint-distance", options->min_joint_distance,
         "Least distance between the two chassis joints of an RS or RR link, mm (0: none); "
         "a constraint for ipopt and nlopt-slsqp, checked for every result")
      ->check(FiniteNumber(0.0, 1e5, /*min_inclusive=*/true))
      ->capture_default_str();
  cmd->add_option("--link-length", options->link_length,
                  "MIN:MAX: every link length (a carrier point to its chassis joint at design), "
                  "mm; a constraint as --min-joint-distance");
  AddListOption(cmd, "--max-variation", &options->max_variation,
                "CRITERION=BOUND,...: |variation from design| of the criterion at most BOUND "
                "(mm or deg) at every position (an epsilon-constraint, as --min-joint-distance)");
}

std::optional<std::pair<double, double>> LinkLengthLimits(const ConstraintOptions& options) {
  if (options.link_length.empty()) return std::nullopt;
  return ParseLinkLength(options.link_length);
}

std::vector<std::pair<Criterion, double>> MaxVariationBounds(const ConstraintOptions& options) {
  return ParseCriterionValues("--max-variation", options.max_variation,
                              "CRITERION=BOUND with a criterion of " + CriterionNameList() +
                                  " and a decimal bound of 0 or more (mm or deg)",
                              [](double bound) { return bound >= 0.0; });
}

}  // namespace suspopt::cli

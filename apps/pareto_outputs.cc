#include "apps/pareto_outputs.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "apps/front_plot.h"
#include "apps/plot_files.h"
#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"

namespace suspopt::cli {

ParetoOutputs::ParetoOutputs(std::string dir, std::vector<int> exports)
    : dir_(std::move(dir)), exports_(std::move(exports)) {}

std::string ParetoOutputs::DesignPath(int k) const {
  return dir_ + "/design_" + std::to_string(k) + ".yaml";
}

std::vector<std::string> ParetoOutputs::Paths() const {
  std::vector<std::string> paths = {dir_ + "/front.csv", dir_ + "/pareto.json"};
  for (const std::string& p : PlotPaths(dir_ + "/front")) paths.push_back(p);
  for (int k : exports_) paths.push_back(DesignPath(k));
  return paths;
}

std::vector<std::string> ParetoOutputs::Write(const ParetoReport& report,
                                              const ParetoStudySpec& spec) const {
  const std::vector<ParetoDesign>& front = report.search.front;
  for (int k : exports_) {
    if (k < 0 || static_cast<std::size_t>(k) >= front.size()) {
      throw UsageError("--export " + std::to_string(k) + ": the front has designs 0 to " +
                       std::to_string(front.size() - 1) + "; nothing written");
    }
  }
  std::vector<std::string> written = {dir_ + "/front.csv"};
  WriteOutputFile(written.back(), FrontCsv(report));
  for (int k : exports_) {
    std::ostringstream file;
    WriteMechanismFile(report.designs[static_cast<std::size_t>(k)], file,
                       "design " + std::to_string(k) + " of the Pareto front of suspopt pareto");
    written.push_back(DesignPath(k));
    WriteOutputFile(written.back(), file.str());
  }
  std::vector<std::string> axes;  // the objectives with their units
  for (std::size_t k = 0; k < report.names.size(); ++k) {
    axes.push_back(report.names[k] + " [" + report.units[k] + "]");
  }
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : front) points.push_back(d.objectives);
  PlotFront(
      report.mechanism + ": Pareto front", axes, points,
      report.initial_assembles ? std::optional(report.search.initial_objectives) : std::nullopt,
      dir_ + "/front");
  written.push_back(dir_ + "/front.svg");
  written.push_back(dir_ + "/pareto.json");
  WriteOutputFile(written.back(), ToJson(report, spec).dump(1) + "\n");
  RemoveStaleDesigns();
  return written;
}

void ParetoOutputs::RemoveStaleDesigns() const {
  constexpr std::string_view kPrefix = "design_", kSuffix = ".yaml";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= kPrefix.size() + kSuffix.size() || !name.starts_with(kPrefix) ||
        !name.ends_with(kSuffix)) {
      continue;
    }
    const std::string_view digits = std::string_view(name).substr(
        kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size());
    int k = -1;
    const auto [end, status] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (status != std::errc() || end != digits.data() + digits.size() ||
        std::find(exports_.begin(), exports_.end(), k) != exports_.end()) {
      continue;
    }
    std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace suspopt::cli

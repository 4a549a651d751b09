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

ParetoOutputs::ParetoOutputs(std::string dir, std::vector<int> exports, bool right_files)
    : dir_(std::move(dir)), exports_(std::move(exports)), right_files_(right_files) {}

std::string ParetoOutputs::DesignPath(int k) const {
  return dir_ + "/design_" + std::to_string(k) + ".yaml";
}

std::vector<std::string> ParetoOutputs::Paths() const {
  std::vector<std::string> paths = {dir_ + "/front.csv", dir_ + "/pareto.json"};
  for (const std::string& p : PlotPaths(dir_ + "/front")) paths.push_back(p);
  for (int k : exports_) {
    paths.push_back(DesignPath(k));
    if (right_files_) paths.push_back(TaggedPath(DesignPath(k), "right"));
  }
  return paths;
}

void ParetoOutputs::CheckExports(std::size_t front_size) const {
  for (int k : exports_) {
    if (k < 0 || static_cast<std::size_t>(k) >= front_size) {
      throw UsageError("--export " + std::to_string(k) + ": the front has designs 0 to " +
                       std::to_string(front_size - 1) + "; nothing written");
    }
  }
}

void ParetoOutputs::WriteFrontAndJson(const std::string& title,
                                      const std::vector<std::string>& axes,
                                      const ParetoResult& search, bool initial_assembles,
                                      const nlohmann::json& json,
                                      std::vector<std::string>* written) const {
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : search.front) points.push_back(d.objectives);
  PlotFront(title, axes, points,
            initial_assembles ? std::optional(search.initial_objectives) : std::nullopt,
            dir_ + "/front");
  written->push_back(dir_ + "/front.svg");
  written->push_back(dir_ + "/pareto.json");
  WriteOutputFile(written->back(), json.dump(1) + "\n");
  RemoveStaleDesigns();
}

std::vector<std::string> ParetoOutputs::Write(const AxleParetoReport& report) const {
  CheckExports(report.search.front.size());
  std::vector<std::string> written = {dir_ + "/front.csv"};
  WriteOutputFile(written.back(), AxleFrontCsv(report));
  for (int k : exports_) {
    AxleDesign design = report.designs[static_cast<std::size_t>(k)];
    const std::string comment =
        "design " + std::to_string(k) + " of the Pareto front of suspopt pareto";
    if (design.right) {
      const std::string right = TaggedPath(DesignPath(k), "right");
      design.left.axle->right_file = std::filesystem::path(right).filename().string();
      written.push_back(right);
      WriteOutputFile(right, MechanismFileText(*design.right, comment));
    }
    written.push_back(DesignPath(k));
    WriteOutputFile(written.back(), MechanismFileText(design.left, comment));
  }
  std::vector<std::string> axes;
  for (const std::string& name : report.names) axes.push_back(name + " [tolerances]");
  WriteFrontAndJson(report.objectives->problem().initial().left.name + ": Pareto front", axes,
                    report.search, report.search.initial_objectives[0] < kInfeasibleObjective,
                    ToJson(report), &written);
  return written;
}

std::vector<std::string> ParetoOutputs::Write(const ParetoReport& report,
                                              const ParetoStudySpec& spec) const {
  CheckExports(report.search.front.size());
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
  WriteFrontAndJson(report.mechanism + ": Pareto front", axes, report.search,
                    report.initial_assembles, ToJson(report, spec), &written);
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

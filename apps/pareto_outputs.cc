#include "apps/pareto_outputs.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <utility>

#include "apps/front_plot.h"
#include "apps/plot_files.h"
#include "core/common/error.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"
#include "core/io/staged_directory.h"

namespace suspopt::cli {

ParetoOutputs::ParetoOutputs(std::string dir, std::vector<int> exports, bool right_files)
    : dir_(std::move(dir)), exports_(std::move(exports)), right_files_(right_files) {}

namespace {

// design_K.yaml and design_K.right.yaml for a number K.
bool IsDesignFile(std::string_view name) {
  constexpr std::string_view kPrefix = "design_";
  if (!name.starts_with(kPrefix)) return false;
  name.remove_prefix(kPrefix.size());
  for (const std::string_view suffix : {".right.yaml", ".yaml"}) {
    if (name.size() > suffix.size() && name.ends_with(suffix)) {
      const std::string_view digits = name.substr(0, name.size() - suffix.size());
      return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
    }
  }
  return false;
}

}  // namespace

bool ParetoOutputs::IsRunFile(std::string_view name) {
  // A killed run's temporary, ".NAME.XXXXXX", goes with the run.
  if (name.size() > 8 && name.front() == '.' && name[name.size() - 7] == '.') {
    name = name.substr(1, name.size() - 8);
  }
  return name == "front.csv" || name == "pareto.json" || name == "front.svg" ||
         name == "front.png" || name == "front.gp" || IsDesignFile(name);
}

std::string ParetoOutputs::DesignPath(const std::string& dir, int k) {
  return dir + "/design_" + std::to_string(k) + ".yaml";
}

std::vector<std::string> ParetoOutputs::Paths() const {
  std::vector<std::string> paths = {dir_ + "/front.csv", dir_ + "/pareto.json"};
  for (const std::string& p : PlotPaths(dir_ + "/front")) paths.push_back(p);
  for (int k : exports_) {
    paths.push_back(DesignPath(dir_, k));
    if (right_files_) paths.push_back(TaggedPath(DesignPath(dir_, k), "right"));
  }
  return paths;
}

void ParetoOutputs::CheckDirectory() const {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(fs::absolute(dir_, ec), ec);
  const fs::path here = fs::current_path(ec);
  const auto [end, _] = std::mismatch(dir.begin(), dir.end(), here.begin(), here.end());
  if (!ec && end == dir.end()) {
    throw UsageError("--out " + dir_ +
                     ": a run replaces its directory whole; give one that is not the current "
                     "directory or above it");
  }
  CheckWritableDirectory(dir.parent_path().string());
}

void ParetoOutputs::CheckExports(std::size_t front_size) const {
  for (int k : exports_) {
    if (k < 0 || static_cast<std::size_t>(k) >= front_size) {
      throw UsageError("--export " + std::to_string(k) + ": the front has designs 0 to " +
                       std::to_string(front_size - 1) + "; nothing written");
    }
  }
}

void ParetoOutputs::WriteFrontAndJson(const std::string& dir, const std::string& title,
                                      const std::vector<std::string>& axes,
                                      const ParetoResult& search, bool initial_assembles,
                                      const nlohmann::json& json) {
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : search.front) points.push_back(d.objectives);
  PlotFront(title, axes, points,
            initial_assembles ? std::optional(search.initial_objectives) : std::nullopt,
            dir + "/front");
  WriteOutputFile(dir + "/pareto.json", json.dump(1) + "\n");
}

std::vector<std::string> ParetoOutputs::Written() const {
  std::vector<std::string> written = {dir_ + "/front.csv"};
  for (int k : exports_) {
    if (right_files_) written.push_back(TaggedPath(DesignPath(dir_, k), "right"));
    written.push_back(DesignPath(dir_, k));
  }
  written.push_back(dir_ + "/front.svg");
  written.push_back(dir_ + "/pareto.json");
  return written;
}

std::vector<std::string> ParetoOutputs::Write(const AxleParetoReport& report) const {
  CheckExports(report.search.front.size());
  StagedDirectory staged(dir_);
  const std::string& dir = staged.path();
  WriteOutputFile(dir + "/front.csv", AxleFrontCsv(report));
  for (int k : exports_) {
    AxleDesign design = report.designs[static_cast<std::size_t>(k)];
    const std::string comment =
        "design " + std::to_string(k) + " of the Pareto front of suspopt pareto";
    if (design.right) {
      const std::string right = TaggedPath(DesignPath(dir, k), "right");
      design.left.axle->right_file = std::filesystem::path(right).filename().string();
      WriteOutputFile(right, MechanismFileText(*design.right, comment));
    }
    WriteOutputFile(DesignPath(dir, k), MechanismFileText(design.left, comment));
  }
  std::vector<std::string> axes;
  for (const std::string& name : report.names) axes.push_back(name + " [tolerances]");
  WriteFrontAndJson(dir, report.objectives->problem().initial().left.name + ": Pareto front", axes,
                    report.search, report.search.initial_objectives[0] < kInfeasibleObjective,
                    ToJson(report));
  staged.Commit(IsRunFile);
  return Written();
}

std::vector<std::string> ParetoOutputs::Write(const ParetoReport& report,
                                              const ParetoStudySpec& spec) const {
  CheckExports(report.search.front.size());
  StagedDirectory staged(dir_);
  const std::string& dir = staged.path();
  WriteOutputFile(dir + "/front.csv", FrontCsv(report));
  for (int k : exports_) {
    WriteOutputFile(DesignPath(dir, k),
                    MechanismFileText(
                        report.designs[static_cast<std::size_t>(k)],
                        "design " + std::to_string(k) + " of the Pareto front of suspopt pareto"));
  }
  std::vector<std::string> axes;  // the objectives with their units
  for (std::size_t k = 0; k < report.names.size(); ++k) {
    axes.push_back(report.names[k] + " [" + report.units[k] + "]");
  }
  WriteFrontAndJson(dir, report.mechanism + ": Pareto front", axes, report.search,
                    report.initial_assembles, ToJson(report, spec));
  staged.Commit(IsRunFile);
  return Written();
}

}  // namespace suspopt::cli

// The files `suspopt pareto` writes into its output directory: front.csv, pareto.json, the
// front's scatter matrix (front.svg, front.png, front.gp) and design_K.yaml for every exported
// design K of front.csv.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "usecases/axle_pareto_study.h"
#include "usecases/pareto_study.h"

namespace suspopt::cli {

class ParetoOutputs {
 public:
  // The files of directory `dir` with the designs `exports` (indices into the front); an axle
  // with an explicit right corner (`right_files`) exports design_K.right.yaml beside each.
  ParetoOutputs(std::string dir, std::vector<int> exports, bool right_files = false);

  // Every file Write may write, for the collision checks before the study runs.
  std::vector<std::string> Paths() const;

  // Writes the files of `report` (run with `spec`) and removes the design_K.yaml an earlier run
  // left that this one did not export (their K would name other designs of this front). Checks
  // everything before the first file is written, so that a failure keeps the earlier run's files
  // whole. Returns the paths written, the plot as its .svg. Throws UsageError when an export is
  // not a design of the front, OutputError when a file cannot be written, InputError when gnuplot
  // fails.
  std::vector<std::string> Write(const ParetoReport& report, const ParetoStudySpec& spec) const;
  // The same for an axle's front (AxleFrontCsv, its ToJson, the exported designs' files).
  std::vector<std::string> Write(const AxleParetoReport& report) const;

 private:
  std::string DesignPath(int k) const;
  void CheckExports(std::size_t front_size) const;
  // The scatter matrix and pareto.json, appended to `written`.
  void WriteFrontAndJson(const std::string& title, const std::vector<std::string>& axes,
                         const ParetoResult& search, bool initial_assembles,
                         const nlohmann::json& json, std::vector<std::string>* written) const;
  void RemoveStaleDesigns() const;

  std::string dir_;
  std::vector<int> exports_;
  bool right_files_ = false;
};

}  // namespace suspopt::cli

// The files `suspopt pareto` writes into its output directory: front.csv, pareto.json, the
// front's scatter matrix (front.svg, front.png, front.gp) and design_K.yaml for every exported
// design K of front.csv.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>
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

  // Before the study runs: refuses (UsageError) a directory that is the current one or above it,
  // which a run cannot replace, and (OutputError) one whose parent cannot be written.
  void CheckDirectory() const;

  // Writes the files of `report` (run with `spec`) as one run: into a staging directory beside
  // DIR that replaces it whole when every file is written (core/io/staged_directory.h), so that
  // DIR holds either the earlier run or this one, never a mix, also after a failure or Ctrl-C.
  // What DIR held besides an earlier run's files (IsRunFile) stays. Returns the paths written,
  // the plot as its .svg. Throws UsageError when an export is not a design of the front, before
  // anything is written; OutputError when a file cannot be written, InputError when gnuplot
  // fails.
  std::vector<std::string> Write(const ParetoReport& report, const ParetoStudySpec& spec) const;
  // The same for an axle's front (AxleFrontCsv, its ToJson, the exported designs' files).
  std::vector<std::string> Write(const AxleParetoReport& report) const;

  // Whether a file named `name` in DIR is a run's (front.csv, pareto.json, the plot's files,
  // design_K.yaml, design_K.right.yaml, and a killed run's hidden temporary of one of them).
  static bool IsRunFile(std::string_view name);

 private:
  static std::string DesignPath(const std::string& dir, int k);
  void CheckExports(std::size_t front_size) const;
  // The scatter matrix and pareto.json, into `dir`.
  static void WriteFrontAndJson(const std::string& dir, const std::string& title,
                                const std::vector<std::string>& axes, const ParetoResult& search,
                                bool initial_assembles, const nlohmann::json& json);
  // What Write returns: the run's files in DIR.
  std::vector<std::string> Written() const;

  std::string dir_;
  std::vector<int> exports_;
  bool right_files_ = false;
};

}  // namespace suspopt::cli

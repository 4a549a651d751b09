// The options `optimize` and `identify` share: the robust loss, the starts, the iteration limit,
// the reference curves, the output files and the per-solve lines on stderr.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "apps/optimize_outputs.h"
#include "apps/progress_line.h"
#include "core/kinematics/mechanism.h"
#include "problems/design_targets.h"
#include "problems/robust_loss.h"
#include "usecases/optimize.h"

namespace suspopt::cli {

// The options as typed.
struct FitOptions {
  std::string reference;  // curves the result is also compared with (a study's true ones)
  std::string loss = "none";
  double loss_scale = 1.0;
  int max_iterations = 1000;
  int starts = 0;  // random starts besides the design (and the per-joint result)
  std::uint64_t seed = 1;
  std::string out;
  std::string report;
  std::string plot;
  bool quiet = false;

  RobustLoss Loss() const;
  OptimizeOutputs Outputs() const;
  // The reference curves of `mechanism`, read from `reference` (TargetsFromCurves); none without.
  std::vector<CriterionTarget> ReferenceCurves(const Mechanism& mechanism) const;
};

// Adds the options to `cmd`, into *options; `result` names what --out writes ("optimized").
void AddFitOptions(CLI::App* cmd, FitOptions* options, const std::string& result);

// What a command prints while it solves: a progress line before each solve, then the run's lines
// ("suspopt COMMAND: ceres from the design start: ..."), unless quiet.
class SolveLines {
 public:
  SolveLines(std::string command, bool quiet) : command_(std::move(command)), quiet_(quiet) {}
  std::function<void(std::size_t, std::size_t, const std::string&, const std::string&)> OnSolve();
  std::function<void(const OptimizeRun&)> OnRun();
  // After the solves: the random starts that found no design, unless quiet.
  void ReportStarts(int asked, int found) const;

 private:
  std::string command_;
  bool quiet_;
  // Shared with the callbacks, which outlive no solve but may be copied into specs.
  std::shared_ptr<ProgressLine> progress_ = std::make_shared<ProgressLine>(!quiet_);
};

}  // namespace suspopt::cli

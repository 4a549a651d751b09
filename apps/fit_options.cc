#include "apps/fit_options.h"

#include <iostream>

#include "apps/option_checks.h"
#include "core/common/input_limits.h"
#include "core/io/csv_table.h"
#include "problems/design_targets.h"

namespace suspopt::cli {

RobustLoss FitOptions::Loss() const { return {ParseRobustLossKind(loss), loss_scale}; }

OptimizeOutputs FitOptions::Outputs() const {
  return {.mechanism = out, .report = report, .plot_stem = plot.empty() ? "" : PlotStem(plot)};
}

std::vector<CriterionTarget> FitOptions::ReferenceCurves(const Mechanism& mechanism) const {
  if (reference.empty()) return {};
  return TargetsFromCurves(mechanism, ReadCsvTable(reference));
}

void AddFitOptions(CLI::App* cmd, FitOptions* options, const std::string& result) {
  cmd->add_option("--reference", options->reference,
                  "Also report the result's largest deviation from these curves (the columns of "
                  "analyze --out; e.g. the noise-free curves of an identification study)");
  cmd->add_option("--loss", options->loss, "Robust loss for measured curves: none, huber, cauchy")
      ->check(CLI::IsMember(RobustLossNames()))
      ->capture_default_str();
  cmd->add_option("--loss-scale", options->loss_scale,
                  "Where the loss starts to cut, in residual units (1 = one tolerance: 1 mm, "
                  "0.1 deg)")
      ->check(FiniteNumber(limits::kMinLossScale, limits::kMaxLossScale, /*min_inclusive=*/true))
      ->capture_default_str();
  cmd->add_option("--out", options->out, "Write the " + result + " mechanism file");
  cmd->add_option("--plot", options->plot,
                  "Draw every target criterion over the travel (initial, target, per-joint, "
                  "result) to FILE.svg and FILE.png (gnuplot)");
  cmd->add_option("--report", options->report, "Write the JSON report");
  cmd->add_option("--max-iterations", options->max_iterations, "Iteration limit per solve")
      ->check(CLI::Range(1, limits::kMaxFitIterations))
      ->capture_default_str();
  cmd->add_option("--starts", options->starts,
                  "Random starts inside the envelopes besides the design (each solver from each; "
                  "the best result is kept)")
      ->check(CLI::Range(0, limits::kMaxRandomStarts))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the random starts")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{4294967295u}))
      ->capture_default_str();
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
}

std::function<void(std::size_t, std::size_t, const std::string&, const std::string&)>
SolveLines::OnSolve() {
  return
      [command = command_, progress = progress_](
          std::size_t k, std::size_t total, const std::string& solver, const std::string& start) {
        progress->Show("suspopt " + command + ": solve " + std::to_string(k) + " of " +
                       std::to_string(total) + ": " + solver + " from the " + start + " start");
      };
}

std::function<void(const OptimizeRun&)> SolveLines::OnRun() {
  return [command = command_, quiet = quiet_, progress = progress_](const OptimizeRun& run) {
    progress->Clear();
    for (const std::string& line : RunLines(run)) {
      if (!quiet) std::cerr << "suspopt " << command << ": " << line << "\n";
    }
  };
}

void SolveLines::ReportStarts(int asked, int found) const {
  if (found < asked && !quiet_) {
    std::cerr << "suspopt " << command_ << ": " << asked - found << " of " << asked
              << " random starts found no design that assembles over the travel in 100 draws\n";
  }
}

}  // namespace suspopt::cli

#include "apps/pareto_command.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "apps/axle_options.h"
#include "apps/option_checks.h"
#include "apps/pareto_runs.h"
#include "apps/target_options.h"
#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "usecases/pareto_study.h"

namespace suspopt::cli {

void AddParetoCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<ParetoCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "pareto",
      "Pareto front of the whole mechanism's criteria inside the envelopes: NSGA-II (pagmo), "
      "each front design polished by a gradient-based solve; writes front.csv, pareto.json and "
      "a scatter matrix (front.svg, front.png)");
  cmd->add_option("mechanism", options->mechanism, "Mechanism file (YAML)")->required();
  cmd->add_option("--out", options->out, "Output directory (created when missing)")->required();
  AddListOption(cmd, "--objectives", &options->objectives,
                "Criteria, comma-separated, each an objective (default: every target's): " +
                    CriterionNameList());
  cmd->add_option("--measure", options->measure,
                  "Objective per criterion: rms (RMS deviation from the target over the travel, "
                  "in tolerances: 1 mm, 0.1 deg) or max (largest |deviation|, mm or deg)")
      ->check(CLI::IsMember({"rms", "max"}))
      ->capture_default_str();
  AddTargetOptions(cmd, &options->targets);
  cmd->add_option("--population", options->population, "NSGA-II population, a multiple of 4 from 8")
      ->check(CLI::Range(8, 100000))
      ->capture_default_str();
  cmd->add_option("--generations", options->generations, "NSGA-II generations")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of NSGA-II (the same seed gives the same front)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{4294967295u}))
      ->capture_default_str();
  cmd->add_option("--threads", options->threads,
                  "Threads for the evaluations and the polish (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--polish", options->polish,
                  "Solver of the polish and the single-criterion anchors (which nlopt-slsqp "
                  "follows with an epsilon-constraint solve for the other criteria): ceres, "
                  "nlopt-slsqp, or none (the NSGA-II front alone)")
      ->check(CLI::IsMember({"ceres", "nlopt-slsqp", "none"}))
      ->capture_default_str();
  cmd->add_option("--polish-iterations", options->polish_iterations,
                  "Iteration limit of each polish solve")
      ->check(CLI::Range(1, suspopt::limits::kMaxFitIterations))
      ->capture_default_str();
  cmd->add_option("--reference", options->reference,
                  "Reference point of the hypervolume, one value per objective, comma-separated "
                  "(default: the initial design's objectives)")
      ->delimiter(',')
      ->check(FiniteNumber(0.0, kMaxParetoReference));
  cmd->add_option("--export", options->exports,
                  "Write design K of front.csv as DIR/design_K.yaml (comma-separated for several)")
      ->delimiter(',')
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  AddAxleOptimizeOptions(cmd, &options->axle);
  cmd->callback([options, run, cmd] {
    if (options->population % 4 != 0) {
      throw CLI::ValidationError(
          "--population", "must be a multiple of 4, got " + std::to_string(options->population));
    }
    *run = [options, cmd] {
      if (!options->axle.targets.empty()) {
        return RunAxlePareto(*options, GivenOptions(*cmd, {"--objectives", "--measure", "--targets",
                                                           "--gradient", "--free"}));
      }
      if (const auto axle_only = GivenOptions(*cmd, kAxleOptimizeOptionNames); !axle_only.empty()) {
        throw UsageError(axle_only.front() + " is an axle's option: it needs --target");
      }
      return RunPareto(*options);
    };
  });
}

}  // namespace suspopt::cli

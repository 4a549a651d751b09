// The registries are where names live (docs/library.md "Registries"): a solver and a criterion
// registered by this test, in one Add each, are in the command line's help and run through its
// commands like the built-in ones.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/cli.h"
#include "cli_test_support.h"
#include "core/io/csv_table.h"
#include "core/kinematics/channel.h"
#include "core/kinematics/criterion.h"
#include "solvers/solver_registry.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::Scratch;

// Steepest descent with a halving step on the objective: a solver of this test's own, as a user
// would add one (only Minimize; the solve protocol does the rest).
class HalvingDescent final : public Solver {
 public:
  std::string name() const override { return "test-descent"; }
  std::string Unsupported(const Problem& problem) const override {
    return problem.has_derivatives() && !problem.has_constraints()
               ? ""
               : "test-descent needs gradients and no constraints";
  }
  bool handles_constraints() const override { return false; }
  nlohmann::json options() const override { return {{"method", "steepest descent"}}; }

 private:
  void Minimize(const CountingProblem& problem, const SolveLimits&,
                SolverSummary* summary) const override {
    const int n = problem.parameter_count();
    Eigen::VectorXd x = problem.start(), g(n), trial(n);
    double f = 0.0, step = 1e-3;
    if (!problem.Objective(x.data(), &f, g.data())) return;
    int iterations = 0;
    for (; iterations < 20 && step > 1e-12; ++iterations) {
      trial = (x - step * g).cwiseMax(problem.lower_bounds()).cwiseMin(problem.upper_bounds());
      double ft = 0.0;
      if (problem.Objective(trial.data(), &ft, nullptr) && ft < f) {
        x = trial;
        f = ft;
        problem.Objective(x.data(), &f, g.data());
        step *= 2.0;
      } else {
        step *= 0.5;
      }
    }
    summary->parameters = x;
    summary->iterations = iterations;
    summary->status = SolverStatus::kIterationLimit;
    summary->message = "20 steps";
  }
};

// A quantity of this test's own: the wheel centre's height above its contact point.
template <class T>
T CentreAboveContactMm(const ChannelContext&, const WheelState<T>& w, int) {
  return w.center.z() - w.contact.z();
}

// Registers once per process: a trail criterion, a channel and a criterion reading it, and the
// test's solver.
void RegisterOnce() {
  static const bool registered = [] {
    CriterionRegistry::Global().Add({.name = "trail",
                                     .channel = "mechanical_trail_mm",
                                     .unit = "mm",
                                     .tolerance = 1.0,
                                     .from_design = true,
                                     .sign = "+ = more trail"});
    SolverRegistry::Global().Add({.name = "test-descent",
                                  .help = "steepest descent, this test's own",
                                  .uses = {SolverUse::kGeneral, SolverUse::kWholeMechanism},
                                  .make = [](const SolverSettings&, SolverUse) {
                                    return std::make_unique<HalvingDescent>();
                                  }});
    ChannelRegistry::Global().Add(
        {.name = "centre_above_contact_mm",
         .unit = "mm",
         .definition = "Z of the wheel centre less Z of the contact point",
         .kind = Channel::Kind::kValue,
         .value = &CentreAboveContactMm<double>,
         .dual = &CentreAboveContactMm<Dual>});
    CriterionRegistry::Global().Add({.name = "centre_height",
                                     .channel = "centre_above_contact_mm",
                                     .tolerance = 1.0,
                                     .from_design = true,
                                     .sign = "+ = the centre rises above the contact point"});
    return true;
  }();
  (void)registered;
}

// `suspopt ARGS` in this process, with its standard output captured.
struct InProcessRun {
  int status;
  std::string out;
};
InProcessRun RunInProcess(std::vector<std::string> args) {
  args.insert(args.begin(), "suspopt");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  const std::string path = Scratch() + "/stdout.txt";
  std::fflush(stdout);
  const int saved = dup(STDOUT_FILENO);
  const int file = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  dup2(file, STDOUT_FILENO);
  close(file);
  const int status = cli::RunSuspopt(static_cast<int>(argv.size()), argv.data());
  std::fflush(stdout);
  dup2(saved, STDOUT_FILENO);
  close(saved);
  return {status, testing::ReadFile(path)};
}

TEST(CliRegistryTest, ARegisteredSolverAndCriterionAreInTheHelp) {
  RegisterOnce();
  const InProcessRun optimize = RunInProcess({"optimize", "--help"});
  EXPECT_EQ(optimize.status, 0);
  EXPECT_NE(optimize.out.find("test-descent"), std::string::npos) << optimize.out;
  EXPECT_NE(optimize.out.find("trail"), std::string::npos) << optimize.out;
  const InProcessRun bench = RunInProcess({"bench", "--help"});
  EXPECT_NE(bench.out.find("test-descent"), std::string::npos) << bench.out;
  const InProcessRun pareto = RunInProcess({"pareto", "--help"});
  EXPECT_NE(pareto.out.find("scrub_radius, trail"), std::string::npos) << pareto.out;
}

// The criterion is a target like the others: its gradient's deviation is reported for the
// design; the solver runs the whole-mechanism problem and a benchmark study.
TEST(CliRegistryTest, ARegisteredSolverAndCriterionRun) {
  RegisterOnce();
  const std::string report = Scratch() + "/report.json";
  const InProcessRun optimize =
      RunInProcess({"optimize", testing::ExamplePath("double_wishbone_front.yaml"), "--gradient",
                    "trail=0.05", "--free", "track,wheelbase,toe,camber", "--solver",
                    "test-descent", "--quiet", "--report", report});
  EXPECT_EQ(optimize.status, 4);  // its 20 steps end at their limit
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(report));
  EXPECT_EQ(json["solver"], "test-descent");
  ASSERT_TRUE(json["criteria"].contains("trail")) << json["criteria"].dump();
  EXPECT_EQ(json["criteria"]["trail"]["unit"], "mm");
  EXPECT_LT(json["criteria"]["trail"]["weighted_rms_deviation"].get<double>(),
            json["criteria"]["trail"]["initial_weighted_rms_deviation"].get<double>());
  const std::string study = Scratch() + "/study";
  const InProcessRun bench = RunInProcess({"bench", "--suite", "mgh", "--filter", "rosenbrock",
                                           "--solvers", "test-descent", "--quiet", "--out", study});
  EXPECT_EQ(bench.status, 0);
  const nlohmann::json results = nlohmann::json::parse(testing::ReadFile(study + "/results.json"));
  ASSERT_FALSE(results["runs"].empty());
  for (const auto& run : results["runs"]) EXPECT_EQ(run["solver"], "test-descent");
}

// A registered channel is a column of `analyze --out` (the centre's height less the contact's, to
// 1e-9 mm), and a criterion that reads it takes its unit.
TEST(CliRegistryTest, ARegisteredChannelIsAColumnAndACriterionsQuantity) {
  RegisterOnce();
  const std::string out = Scratch() + "/curves.csv";
  const InProcessRun analyze = RunInProcess(
      {"analyze", testing::ExamplePath("double_wishbone_front.yaml"), "--quiet", "--out", out});
  ASSERT_EQ(analyze.status, 0);
  const CsvTable table = ReadCsvTable(out);
  ASSERT_NE(table.Find("centre_above_contact_mm"), nullptr);
  for (std::size_t row = 0; row < table.rows(); ++row) {
    EXPECT_NEAR((*table.Find("centre_above_contact_mm"))[row],
                (*table.Find("wheel_center_z_mm"))[row] - (*table.Find("contact_z_mm"))[row], 1e-9);
  }
  EXPECT_EQ(FindCriterion("centre_height")->unit, "mm");
}

TEST(CliRegistryTest, NamesAreCheckedOnAdd) {
  RegisterOnce();
  EXPECT_THROW(SolverRegistry::Global().Add(
                   {.name = "ceres",
                    .help = "again",
                    .uses = {SolverUse::kGeneral},
                    .make = [](const SolverSettings&,
                               SolverUse) { return std::make_unique<HalvingDescent>(); }}),
               std::invalid_argument);
  EXPECT_THROW(SolverRegistry::Global().Add({.name = "a+b", .help = "", .uses = {}, .make = {}}),
               std::invalid_argument);
  EXPECT_THROW(CriterionRegistry::Global().Add(
                   {.name = "rc", .channel = "roll_centre_height_mm", .unit = "mm", .sign = "up"}),
               std::invalid_argument);  // a first-order channel: not a curve a design is fitted by
  EXPECT_THROW(CriterionRegistry::Global().Add(
                   {.name = "track", .channel = "d_track_mm", .unit = "mm", .sign = "outboard"}),
               std::invalid_argument);
  // A unit other than its channel's.
  EXPECT_THROW(CriterionRegistry::Global().Add(
                   {.name = "toe_mm", .channel = "d_toe_deg", .unit = "mm", .sign = "in"}),
               std::invalid_argument);
  // Channels: a name that is no column, one given twice, a value channel without its Dual.
  EXPECT_THROW(ChannelRegistry::Global().Add({.name = "Bad Name",
                                              .unit = "mm",
                                              .value = &CentreAboveContactMm<double>,
                                              .dual = &CentreAboveContactMm<Dual>}),
               std::invalid_argument);
  EXPECT_THROW(ChannelRegistry::Global().Add({.name = "toe_deg",
                                              .unit = "deg",
                                              .value = &CentreAboveContactMm<double>,
                                              .dual = &CentreAboveContactMm<Dual>}),
               std::invalid_argument);
  EXPECT_THROW(ChannelRegistry::Global().Add(
                   {.name = "no_dual_mm", .unit = "mm", .value = &CentreAboveContactMm<double>}),
               std::invalid_argument);
}

}  // namespace
}  // namespace suspopt

// End-to-end tests of `suspopt pareto`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "core/io/csv_table.h"
#include "core/io/mechanism_file.h"
#include "problems/design_targets.h"
#include "problems/whole_mechanism_problem.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

// Small runs: the sanitizer tree runs them too.
const char* const kQuick = " --population 8 --generations 2 --seed 3 --polish-iterations 20";

// The paper's case: front.csv has a row per design of pareto.json's front, the objectives and
// every joint; no row dominates another; the hypervolume is positive and below the reference
// box's volume; an exported design is a mechanism file whose deviations from the targets are the
// row's objectives (recomputed from the file, a round trip through the joints).
TEST(CliParetoTest, WritesTheFrontItsHypervolumeAndAnExportedDesign) {
  const std::string out = Scratch() + "/front";
  const auto r = RunCli("pareto " + testing::ExamplePath("paper_3link_rear.yaml") + kQuick +
                            " --threads 2 --export 0,1 --quiet --out " + out,
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_TRUE(r.stdout_text.empty());
  const CsvTable csv = ReadCsvTable(out + "/front.csv");
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(out + "/pareto.json"));
  const std::vector<std::string> names = {"rms_track", "rms_wheelbase", "rms_toe", "rms_camber"};
  EXPECT_EQ(json["objectives"].get<std::vector<std::string>>(), names);
  ASSERT_GE(csv.rows(), 2u);
  EXPECT_EQ(csv.rows(), json["front"].size());
  for (const char* column : {"design", "rms_track", "rms_camber", "lower_arm.front_x_mm",
                             "toe_link.inner_z_mm", "upper_arm.rear_y_mm"}) {
    EXPECT_NE(csv.Find(column), nullptr) << column;
  }
  std::vector<std::vector<double>> points(csv.rows());
  for (const std::string& n : names) {
    ASSERT_NE(csv.Find(n), nullptr) << n;
    const std::vector<double>& column = *csv.Find(n);
    for (std::size_t d = 0; d < csv.rows(); ++d) points[d].push_back(column[d]);
  }
  for (std::size_t a = 0; a < points.size(); ++a) {
    for (std::size_t b = 0; b < points.size(); ++b) {
      bool no_worse = true, better = false;
      for (std::size_t k = 0; k < names.size(); ++k) {
        no_worse = no_worse && points[a][k] <= points[b][k];
        better = better || points[a][k] < points[b][k];
      }
      EXPECT_FALSE(a != b && no_worse && better) << a << " dominates " << b;
    }
  }
  const double hypervolume = json["hypervolume"]["value"];
  double box = 1.0;
  for (double r : json["hypervolume"]["reference"]) box *= r;
  EXPECT_GT(hypervolume, 0.0);
  EXPECT_LT(hypervolume, box);
  EXPECT_EQ(json["hypervolume"]["reference_kind"], "initial design");
  EXPECT_EQ(json["evaluations"]["count"], 8 + 2 * 8);
  // The targets are the original's scaled curves (the exported file's own synthesis block would
  // scale its own).
  const Mechanism original = testing::LoadExample("paper_3link_rear.yaml");
  const std::vector<CriterionTarget> targets =
      TargetsFromSynthesis(original, *original.description().synthesis);
  for (int k : {0, 1}) {
    const Mechanism exported = LoadMechanism(out + "/design_" + std::to_string(k) + ".yaml");
    const WeightedDeviation deviation = WeightedRmsDeviation(exported, targets);
    for (std::size_t c = 0; c < names.size(); ++c) {
      EXPECT_NEAR(deviation.per_criterion[c], points[static_cast<std::size_t>(k)][c], 1e-6)
          << k << " " << names[c];
    }
  }
  for (const char* file : {"/front.svg", "/front.png", "/front.gp"}) {
    EXPECT_FALSE(testing::ReadFile(out + file).empty()) << file;
  }
  // The scatter matrix: axes with their units, numbered designs, a legend.
  const std::string script = testing::ReadFile(out + "/front.gp");
  for (const char* text :
       {"rms\\_track [tolerances of 1 mm]", "rms\\_camber [tolerances of 0.1 deg]", "with labels",
        "front design (front.csv number)", "initial design"}) {
    EXPECT_NE(script.find(text), std::string::npos) << text;
  }
}

// One thread or two, the same seed writes the same front.csv byte for byte (gradient targets: no
// bump steer and a camber gain, on a mechanism without a synthesis block).
TEST(CliParetoTest, TheSameSeedWritesTheSameFrontOnOneOrTwoThreads) {
  std::vector<std::string> fronts;
  for (const char* threads : {"1", "2"}) {
    const std::string out = Scratch() + "/t" + threads;
    const auto r = RunCli("pareto " + testing::ExamplePath("double_wishbone_front.yaml") + kQuick +
                              " --gradient toe=0,camber=-0.02 --polish none --quiet --threads " +
                              threads + " --out " + out,
                          Scratch());
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    fronts.push_back(testing::ReadFile(out + "/front.csv"));
  }
  EXPECT_FALSE(fronts[0].empty());
  EXPECT_EQ(fronts[0], fronts[1]);
}

// The objectives of --objectives, the max measure, and the table on stdout.
TEST(CliParetoTest, ChosenObjectivesAndTheMaxMeasure) {
  const std::string out = Scratch() + "/front";
  const auto r = RunCli("pareto " + testing::ExamplePath("paper_3link_rear.yaml") + kQuick +
                            " --objectives toe,camber --measure max --polish none --out " + out,
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(out + "/pareto.json"));
  EXPECT_EQ(json["objectives"].get<std::vector<std::string>>(),
            (std::vector<std::string>{"max_toe", "max_camber"}));
  EXPECT_NE(r.stdout_text.find("hypervolume"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("max_camber"), std::string::npos) << r.stdout_text;
  // Largest |deviation| in degrees: the paper's q = 0.3 leaves 70 % of camber's 1.8 degrees.
  const double initial_camber = json["initial"]["max_camber"];
  EXPECT_GT(initial_camber, 0.5);
  EXPECT_LT(initial_camber, 5.0);
}

// A directory holds one run's files: a run that fails on --export leaves the earlier run's whole
// (no file replaced), and a later run removes the designs it did not export (their numbers would
// name other designs of its front).
TEST(CliParetoTest, ADirectoryHoldsOneRunsFiles) {
  const std::string out = Scratch() + "/front";
  const std::string run =
      "pareto " + testing::ExamplePath("paper_3link_rear.yaml") + kQuick + " --polish none --quiet";
  ASSERT_EQ(RunCli(run + " --export 0,1 --out " + out, Scratch()).exit_code, 0);
  const std::vector<std::string> files = {"front.csv", "pareto.json",   "front.svg",    "front.png",
                                          "front.gp",  "design_0.yaml", "design_1.yaml"};
  std::vector<std::string> before;
  for (const std::string& f : files) before.push_back(testing::ReadFile(out + "/" + f));
  const auto failed =
      RunCli(run + " --objectives toe,camber --export 0,99 --out " + out, Scratch());
  EXPECT_EQ(failed.exit_code, 2);
  EXPECT_NE(failed.stderr_text.find("--export 99: the front has designs 0 to"), std::string::npos)
      << failed.stderr_text;
  EXPECT_NE(failed.stderr_text.find("nothing written"), std::string::npos) << failed.stderr_text;
  for (std::size_t k = 0; k < files.size(); ++k) {
    EXPECT_EQ(testing::ReadFile(out + "/" + files[k]), before[k]) << files[k];
  }
  testing::WriteFile(out + "/design_notes.yaml", "kept: true\n");
  ASSERT_EQ(RunCli(run + " --export 0 --out " + out, Scratch()).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(out + "/design_0.yaml"));
  EXPECT_FALSE(std::filesystem::exists(out + "/design_1.yaml"));
  EXPECT_TRUE(std::filesystem::exists(out + "/design_notes.yaml"));  // not a design of ours
}

TEST(CliParetoTest, BadInputIsOneLineAndAnExitStatus) {
  const std::string paper = testing::ExamplePath("paper_3link_rear.yaml");
  const std::string text = testing::ReadFile(paper);
  const std::string excluded = Scratch() + "/excluded.yaml";
  testing::WriteFile(excluded,
                     testing::Replaced(text, "    default: {half_width: [50.0, 50.0, 50.0]}",
                                       "    default: {half_width: [50.0, 50.0, 50.0]}\n"
                                       "    lower_arm.front: {min: [0, 0, 0], max: [1, 1, 1]}"));
  const std::string no_synthesis = Scratch() + "/plain.yaml";
  testing::WriteFile(no_synthesis, text.substr(0, text.find("synthesis:")));
  const std::string curves = Scratch() + "/curves.csv";
  testing::WriteFile(curves, "travel_mm,foo\n0,1\n");
  const std::string out = " --out " + Scratch() + "/out";
  struct Case {
    std::string args;
    int exit_code;
    std::string message;
  };
  const std::vector<Case> cases = {
      {paper + " --objectives track,steer" + out, 2, "unknown criterion 'steer'"},
      {paper + " --objectives track,track" + out, 2, "given twice"},
      {paper + " --objectives toe" + out, 2, "at least two objectives"},
      {paper + " --objectives track,caster" + out, 2, "no target for 'caster'"},
      {paper + " --population 10" + out, 2, "multiple of 4"},
      {paper + " --population 4" + out, 2, "--population"},
      {paper + " --measure median" + out, 2, "--measure"},
      {paper + " --reference 1,2" + out, 2, "4 values expected"},
      {paper + " --reference 1,nan,1,1" + out, 2, "--reference"},
      {paper + " --polish ipopt" + out, 2, "--polish"},
      {paper + " --gradient toe=nan" + out, 2, "--gradient"},
      {paper + " --generations 0 --polish none --export 999" + out, 2, "--export 999"},
      {paper + " --objectives toe,,camber" + out, 2, "--objectives: an empty item"},
      {paper, 2, "--out"},
      {Scratch() + "/missing.yaml" + out, 1, "missing.yaml"},
      {no_synthesis + out, 1, "no synthesis block"},
      {paper + " --targets " + curves + out, 1, curves},
      {excluded + out, 1, "envelope"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto r = RunCli("pareto " + c.args, Scratch());
    EXPECT_EQ(r.exit_code, c.exit_code) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  }
}

}  // namespace
}  // namespace suspopt

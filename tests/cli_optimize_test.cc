// End-to-end tests of `suspopt optimize`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "core/io/csv_table.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

// The paper's case, ±50 mm envelope and the paper's q: the whole-mechanism optimum comes closer
// to all four targets than the per-joint Ipopt synthesis (weighted RMS deviation 1.48), with
// every joint inside its envelope, and the written file reproduces it.
TEST(CliOptimizeTest, PaperCaseBeatsThePerJointSynthesisInsideTheEnvelope) {
  const std::string report = Scratch() + "/whole.json";
  const std::string out = Scratch() + "/whole.yaml";
  const auto r =
      RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                 " --solver ceres,nlopt-slsqp --quiet --report " + report + " --out " + out,
             Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(report));
  const double per_joint = json["per_joint_weighted_rms_deviation"];
  const double whole = json["weighted_rms_deviation"];
  EXPECT_NEAR(per_joint, 1.48, 0.01);
  EXPECT_LT(whole, 0.8 * per_joint);
  for (const auto& joint : json["joints"]) {
    EXPECT_TRUE(joint["inside_envelope"].get<bool>()) << joint["id"];
    EXPECT_LE(joint["envelope_violation_mm"].get<double>(), 1e-6) << joint["id"];
  }
  for (const char* c : {"track", "wheelbase", "toe", "camber"}) {
    EXPECT_TRUE(json["criteria"].contains(c)) << c;
  }
  EXPECT_EQ(json["runs"].size(), 4u);  // two solvers × two starts
  const auto again = RunCli("analyze " + out + " --quiet", Scratch());
  EXPECT_EQ(again.exit_code, 0) << again.stderr_text;
}

TEST(CliOptimizeTest, BadInputIsOneLineAndAnExitStatus) {
  const auto unknown = RunCli(
      "optimize " + testing::ExamplePath("paper_3link_rear.yaml") + " --solver lbfgs", Scratch());
  EXPECT_EQ(unknown.exit_code, 2);
  const std::string plain = Scratch() + "/plain.yaml";
  testing::WriteFile(
      plain,
      testing::ReadFile(testing::ExamplePath("mcpherson_front.yaml"))
          .substr(
              0,
              testing::ReadFile(testing::ExamplePath("mcpherson_front.yaml")).find("synthesis:")));
  const auto none = RunCli("optimize " + plain, Scratch());
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.stderr_text.find("no synthesis block"), std::string::npos) << none.stderr_text;
}

// Identification from a fresh clone: the paper's case with every joint moved 20 mm
// (examples/identification), fitted to the original's `analyze --out` curves, matches them to
// 1e-4 mm / 1e-4° in every criterion (all seven: the paper's four and the steering three).
TEST(CliOptimizeTest, IdentifiesTheShiftedPaperCaseFromItsCurves) {
  const std::string curves = Scratch() + "/original.csv";
  const std::string report = Scratch() + "/identified.json";
  ASSERT_EQ(RunCli("analyze " + testing::ExamplePath("paper_3link_rear.yaml") + " --quiet --out " +
                       curves,
                   Scratch())
                .exit_code,
            0);
  const auto r =
      RunCli("optimize " + testing::ExamplePath("identification/paper_3link_rear_shifted.yaml") +
                 " --targets " + curves + " --quiet --report " + report,
             Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(report));
  EXPECT_EQ(json["targets"], curves);
  EXPECT_EQ(json["criteria"].size(), 7u);
  for (const auto& [name, criterion] : json["criteria"].items()) {
    EXPECT_LT(criterion["max_abs_deviation"].get<double>(), 1e-4) << name;
  }
  EXPECT_EQ(json["runs"].size(), 3u);  // three solvers, the design start only
}

// The committed noisy curves (scripts/noisy-curves: σ = 0.05 mm, 0.01°, 5 % outliers of 20-40 σ)
// of the double wishbone with its joints moved 20 mm: the Huber fit (staged after least squares)
// stays within 3 σ of the noise-free curves in every criterion, and closer than the plain fit in
// the worst one.
TEST(CliOptimizeTest, HuberFitOfNoisyCurvesStaysWithinThreeSigmaOfTheTrueOnes) {
  const std::string truth = Scratch() + "/truth.csv";
  ASSERT_EQ(RunCli("analyze " + testing::ExamplePath("double_wishbone_front.yaml") +
                       " --quiet --out " + truth,
                   Scratch())
                .exit_code,
            0);
  double worst[2] = {0.0, 0.0};
  int run = 0;
  for (const char* loss : {"none", "huber"}) {
    const std::string report = Scratch() + "/" + loss + ".json";
    const auto r = RunCli(
        "optimize " + testing::ExamplePath("identification/double_wishbone_front_shifted.yaml") +
            " --targets " + testing::ExamplePath("identification/double_wishbone_front_noisy.csv") +
            " --reference " + truth + " --loss " + loss +
            " --loss-scale 0.2 --solver ceres --quiet --report " + report,
        Scratch());
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(report));
    EXPECT_EQ(json["loss"]["kind"], loss);
    EXPECT_EQ(json["runs"].size(), std::string(loss) == "none" ? 1u : 2u);
    for (const auto& [name, criterion] : json["criteria"].items()) {
      const double sigma = criterion["unit"] == "mm" ? 0.05 : 0.01;
      worst[run] =
          std::max(worst[run], criterion["reference_max_abs_deviation"].get<double>() / sigma);
    }
    ++run;
  }
  EXPECT_LT(worst[1], 3.0);
  EXPECT_LT(worst[1], worst[0]);
}

// Bad targets: one line naming the file (and line and column where a row is at fault), exit 1;
// a bad loss option, exit 2.
TEST(CliOptimizeTest, BadTargetsAreOneLineAndAnExitStatus) {
  const std::string curves = Scratch() + "/good.csv";
  ASSERT_EQ(RunCli("analyze " + testing::ExamplePath("paper_3link_rear.yaml") + " --quiet --out " +
                       curves,
                   Scratch())
                .exit_code,
            0);
  const std::string good = testing::ReadFile(curves);
  const std::string header = good.substr(0, good.find('\n'));
  const std::string body = good.substr(good.find('\n') + 1);
  const std::string second = body.substr(0, body.find('\n'));  // travel -80
  struct Case {
    const char* name;
    std::string text;
    const char* message;
  };
  const Case cases[] = {
      {"no travel", testing::Replaced(good, "travel_mm,", "t,"), "no travel_mm column"},
      {"no criterion", "travel_mm,toe_deg\n-80,1\n",
       "no criterion column: expected one or more of"},
      {"too few rows", header + "\n" + second + "\n", "1 rows where the travel grid of"},
      {"wrong travel", testing::Replaced(good, "\n-79,", "\n-78.5,"),
       ":3: travel_mm: -78.5 where the travel grid of paper-3link-rear"},
      {"nan", testing::Replaced(good, "\n-79,", "\n-79,nan_marker"), ":3: toe_deg: 'nan_marker"},
      {"nan value",
       "travel_mm,d_track_mm\n" +
           [] {
             std::string rows;
             for (int t = -80; t <= 80; ++t)
               rows += std::to_string(t) + (t == 5 ? ",nan\n" : ",0\n");
             return rows;
           }(),
       ":87: d_track_mm: nan is not a finite target"},
  };
  for (const Case& c : cases) {
    const std::string path = Scratch() + "/" + c.name + ".csv";
    testing::WriteFile(path, c.text);
    const auto r = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                              " --targets '" + path + "' --solver ceres",
                          Scratch());
    EXPECT_EQ(r.exit_code, 1) << c.name;
    EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << c.name << ": " << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << c.name;
  }
  // A steering criterion for a mechanism without a steering axis.
  const std::string path = Scratch() + "/trailing_targets.csv";
  {
    std::string rows = "travel_mm,caster_deg\n";
    for (int t = -80; t <= 80; ++t) rows += std::to_string(t) + ",1\n";
    testing::WriteFile(path, rows);
  }
  const auto steering =
      RunCli("optimize " + testing::ExamplePath("trailing_arm_rear.yaml") + " --targets " + path,
             Scratch());
  EXPECT_EQ(steering.exit_code, 1);
  EXPECT_NE(steering.stderr_text.find("caster_deg: not a target for"), std::string::npos)
      << steering.stderr_text;
  for (const char* option :
       {"--loss tukey", "--loss-scale 0", "--loss-scale nan", "--gradient toe",
        "--gradient bogus=1", "--gradient camber=nan", "--gradient camber=1e9"}) {
    const auto r = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                              " --targets " + curves + " " + option,
                          Scratch());
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.stderr_text;
  }
}

// Gradient targets: no bump steer (toe = 0 per mm) and a camber gain of -0.01 deg/mm, on the
// paper's case inside its envelopes. Measured with SLSQP: the toe variation falls from 16.3 to
// 0.0044 (weighted RMS deviation, 0.1° units) with at most 0.00078° left; the camber deviation
// from 30.3 to 2.10.
TEST(CliOptimizeTest, GradientTargetsRemoveBumpSteerAndSetTheCamberGain) {
  const std::string report = Scratch() + "/gradient.json";
  const auto r =
      RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                 " --gradient toe=0,camber=-0.01 --solver nlopt-slsqp --quiet --report " + report,
             Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const nlohmann::json j = nlohmann::json::parse(testing::ReadFile(report));
  EXPECT_EQ(j["gradients"]["toe"], 0.0);
  EXPECT_EQ(j["gradients"]["camber"], -0.01);
  EXPECT_GT(j["criteria"]["toe"]["initial_weighted_rms_deviation"].get<double>(), 10.0);
  EXPECT_LT(j["criteria"]["toe"]["max_abs_deviation"].get<double>(), 0.01);
  EXPECT_LT(j["criteria"]["camber"]["weighted_rms_deviation"].get<double>(),
            0.1 * j["criteria"]["camber"]["initial_weighted_rms_deviation"].get<double>());
  for (const auto& joint : j["joints"]) EXPECT_TRUE(joint["inside_envelope"].get<bool>());
}

// Link-length limits the paper's optimum breaks (its lower arm's front joint ends 327 mm from the
// ball joint): the solvers that take constraints meet them and one of theirs is the result;
// limits no design can meet (every link is longer than 200 mm) are reported as violated, exit 4.
TEST(CliOptimizeTest, LinkLengthLimitsAreMetOrReported) {
  const std::string report = Scratch() + "/limited.json";
  const auto met =
      RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                 " --solver ceres,nlopt-slsqp --link-length 150:300 --report " + report,
             Scratch());
  ASSERT_EQ(met.exit_code, 0) << met.stderr_text;
  EXPECT_NE(met.stdout_text.find("link lengths in [150, 300] mm: met"), std::string::npos)
      << met.stdout_text;
  const nlohmann::json json = nlohmann::json::parse(testing::ReadFile(report));
  EXPECT_EQ(json["solver"], "nlopt-slsqp");
  EXPECT_TRUE(json["constraints"]["satisfied"].get<bool>());
  EXPECT_LE(json["constraints"]["violation"].get<double>(), 1e-6);
  bool constrained_stage = false;
  for (const auto& run : json["runs"]) constrained_stage |= run["stage"] == "constrained";
  EXPECT_TRUE(constrained_stage);

  const auto violated = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                                   " --solver nlopt-slsqp --link-length 100:200",
                               Scratch());
  EXPECT_EQ(violated.exit_code, 4) << violated.stderr_text;
  EXPECT_NE(violated.stdout_text.find(": VIOLATED by "), std::string::npos) << violated.stdout_text;
  for (const char* bad : {"--link-length 5", "--link-length 300:100", "--link-length a:b",
                          "--link-length 1:inf", "--min-joint-distance -1"}) {
    const auto r =
        RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") + " " + bad, Scratch());
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.stderr_text;
  }
}

// An ε-constraint the paper's optimum breaks (its camber varies by up to 1.3°): the result keeps
// |camber variation| ≤ 1° at every position, read back from `analyze --out` of the written file.
TEST(CliOptimizeTest, MaxVariationIsAnEpsilonConstraint) {
  const std::string out = Scratch() + "/bounded.yaml";
  const std::string curves = Scratch() + "/bounded.csv";
  const auto r = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                            " --solver ceres,nlopt-slsqp --max-variation camber=1.0 --out " + out,
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("|camber| <= 1 deg: met"), std::string::npos) << r.stdout_text;
  ASSERT_EQ(RunCli("analyze " + out + " --quiet --out " + curves, Scratch()).exit_code, 0);
  const CsvTable table = ReadCsvTable(curves);
  const std::vector<double>& camber = *table.Find("d_camber_deg");
  double worst = 0.0;
  for (const double v : camber) worst = std::max(worst, std::abs(v));
  EXPECT_LE(worst, 1.0 + 1e-6);
  EXPECT_GT(worst, 0.99);  // the bound is active
  for (const char* bad : {"--max-variation foo=1", "--max-variation toe=-1", "--max-variation toe",
                          "--max-variation toe=nan"}) {
    const auto b =
        RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") + " " + bad, Scratch());
    EXPECT_EQ(b.exit_code, 2) << bad << ": " << b.stderr_text;
  }
}

// --plot draws every target criterion: STEM.svg, STEM.png and the script STEM.gp, each curve
// named; a plot path that collides with another output is a usage error.
TEST(CliOptimizeTest, PlotDrawsEveryCriterion) {
  const std::string stem = Scratch() + "/whole";
  const auto r = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                            " --solver nlopt-slsqp --quiet --plot " + stem + ".svg",
                        Scratch());
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const std::string svg = testing::ReadFile(stem + ".svg");
  for (const char* text :
       {"<svg", "track", "wheelbase", "toe", "camber", "per-joint synthesis", "target", "result"}) {
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  }
  EXPECT_EQ(testing::ReadFile(stem + ".png").substr(1, 3), "PNG");
  EXPECT_NE(testing::ReadFile(stem + ".gp").find("$curves << EOD"), std::string::npos);
  const auto clash = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                                " --plot " + stem + ".svg --report " + stem + ".svg",
                            Scratch());
  EXPECT_EQ(clash.exit_code, 2) << clash.stderr_text;
}

// --starts adds seeded random starts (each solver from each; the same seed, the same runs), and
// the best of all runs is kept.
TEST(CliOptimizeTest, RandomStartsAreSeededAndJoinTheRuns) {
  const std::string base = "optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                           " --solver ceres --quiet --starts 3 --report ";
  const std::string first = Scratch() + "/first.json", second = Scratch() + "/second.json";
  ASSERT_EQ(RunCli(base + first + " --seed 11", Scratch()).exit_code, 0);
  ASSERT_EQ(RunCli(base + second + " --seed 11", Scratch()).exit_code, 0);
  const nlohmann::json a = nlohmann::json::parse(testing::ReadFile(first));
  const nlohmann::json b = nlohmann::json::parse(testing::ReadFile(second));
  ASSERT_EQ(a["runs"].size(), 5u);  // design, per-joint, three random
  double best = INFINITY;
  for (std::size_t k = 0; k < a["runs"].size(); ++k) {
    EXPECT_EQ(a["runs"][k]["start"], b["runs"][k]["start"]);
    EXPECT_EQ(a["runs"][k]["summary"]["final_cost"], b["runs"][k]["summary"]["final_cost"]);
    best = std::min(best, a["runs"][k]["summary"]["final_cost"].get<double>());
  }
  EXPECT_EQ(a["runs"][4]["start"], "random-3");
  EXPECT_EQ(a["solver_summary"]["final_cost"].get<double>(), best);
}

// The progress line: on a terminal (a pseudo-terminal from script(1)) a run past its delay
// (SUSPOPT_PROGRESS_DELAY_S, 0 here; 1 s by default) shows "solve K of N" lines, each erased; in
// a pipe or file there is none.
TEST(CliOptimizeTest, ProgressLineOnlyOnATerminal) {
  const std::string command = "SUSPOPT_PROGRESS_DELAY_S=0 " + std::string(SUSPOPT_CLI) +
                              " optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                              " --solver ceres --starts 2 --seed 2";
  const std::string typescript = Scratch() + "/typescript";
  ASSERT_EQ(std::system(("script -qec '" + command + " > /dev/null' '" + typescript + "'").c_str()),
            0);
  const std::string terminal = testing::ReadFile(typescript);
  EXPECT_NE(terminal.find("\r\033[Ksuspopt optimize: solve "), std::string::npos) << terminal;
  EXPECT_NE(terminal.find(" of 4: ceres from the random-"), std::string::npos) << terminal;
  const auto piped = testing::RunShell(
      "SUSPOPT_PROGRESS_DELAY_S=0 " + std::string(SUSPOPT_CLI) + " optimize " +
          testing::ExamplePath("paper_3link_rear.yaml") + " --solver ceres --starts 2 --seed 2",
      Scratch() + "/stderr.txt");
  ASSERT_EQ(piped.exit_code, 0);
  EXPECT_EQ(piped.stderr_text.find('\r'), std::string::npos);
  EXPECT_EQ(piped.stderr_text.find("solve 1 of"), std::string::npos);
}

}  // namespace
}  // namespace suspopt

// End-to-end tests of `suspopt synthesize`.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

const std::string kPaper = testing::ExamplePath("paper_3link_rear.yaml");

TEST(CliSynthesizeTest, WritesAMechanismTheAnalysisLoadsAndAReport) {
  const std::string dir = Scratch();
  const auto r = RunCli("synthesize " + kPaper + " --solver ipopt --out " + dir +
                            "/result.yaml --report " + dir + "/report.json",
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("synthesized with ipopt"), std::string::npos);
  EXPECT_NE(r.stdout_text.find("toe_link.inner"), std::string::npos);
  const nlohmann::json report = nlohmann::json::parse(testing::ReadFile(dir + "/report.json"));
  EXPECT_EQ(report["mechanism"], "paper-3link-rear");
  EXPECT_EQ(report["solver"], "ipopt");
  EXPECT_EQ(report["status"], "converged");
  for (const char* criterion : {"track", "wheelbase", "toe", "camber"}) {
    const auto& c = report["criteria"][criterion];
    for (const char* field :
         {"unit", "initial_max", "imposed_max", "achieved_max", "rms_deviation", "max_deviation"}) {
      EXPECT_TRUE(c.contains(field)) << criterion << "." << field;
    }
    EXPECT_LT(c["achieved_max"].get<double>(), c["initial_max"].get<double>()) << criterion;
  }
  ASSERT_EQ(report["joints"].size(), 5u);
  for (const auto& joint : report["joints"]) {
    EXPECT_TRUE(joint["inside_envelope"].get<bool>()) << joint["id"];
    EXPECT_LE(joint["envelope_violation_mm"].get<double>(), 1e-6);
    EXPECT_EQ(joint["result"].size(), 3u);
  }
  ASSERT_EQ(report["fits"].size(), 5u);
  EXPECT_EQ(report["fits"][0]["singular_values"].size(), 3u);
  EXPECT_EQ(report["fits"][0]["solver_record"]["status"], "converged");
  EXPECT_GT(report["fits"][0]["solver_record"]["iterations"].get<int>(), 0);

  const auto analysis =
      RunCli("analyze " + dir + "/result.yaml --quiet --out " + dir + "/a.csv", dir);
  EXPECT_EQ(analysis.exit_code, 0) << analysis.stderr_text;
}

TEST(CliSynthesizeTest, SeveralSolversAndThePlot) {
  const std::string dir = Scratch();
  const auto r = RunCli("synthesize " + kPaper + " --solver lls,ceres,ipopt --quiet --report " +
                            dir + "/report.json --plot " + dir + "/criteria.svg",
                        dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  for (const char* solver : {"lls", "ceres", "ipopt"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/report." + solver + ".json")) << solver;
  }
  EXPECT_GT(std::filesystem::file_size(dir + "/criteria.png"), 10000u);
  const std::string svg = testing::ReadFile(dir + "/criteria.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("achieved (ceres)"), std::string::npos);
  EXPECT_NE(svg.find("wheel travel dz [mm]"), std::string::npos);
}

struct BadSynthesis {
  const char* label;
  std::string args;
  std::string file_text;  // replaces the synthesis block of the paper case when not empty
  const char* message;
  int exit_code;
};

void PrintTo(const BadSynthesis& c, std::ostream* os) { *os << c.label; }

class CliSynthesizeBadInputTest : public ::testing::TestWithParam<BadSynthesis> {};

std::string PaperWithSynthesis(const std::string& block) {
  std::string text = testing::ReadFile(kPaper);
  return text.substr(0, text.find("synthesis:")) + block;
}

TEST_P(CliSynthesizeBadInputTest, FailsWithOneLineAndStatus) {
  const BadSynthesis& c = GetParam();
  const std::string dir = Scratch();
  std::string args = c.args;
  if (!c.file_text.empty()) {
    testing::WriteFile(dir + "/bad.yaml", c.file_text);
    args = dir + "/bad.yaml " + args;
  }
  const auto r = RunCli("synthesize " + args, dir);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << r.stderr_text;
  EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
}

INSTANTIATE_TEST_SUITE_P(
    Table, CliSynthesizeBadInputTest,
    ::testing::Values(
        BadSynthesis{"missing synthesis block", "--quiet", PaperWithSynthesis(""),
                     "no synthesis block", 1},
        BadSynthesis{
            "q above 1", "--quiet",
            PaperWithSynthesis(
                "synthesis:\n  scale: {track: 1.5, wheelbase: 0.05, camber: 0.3, toe: 0.05}\n"),
            "scale coefficient track = 1.5 is outside [0, 1]", 1},
        BadSynthesis{
            "q missing", "--quiet",
            PaperWithSynthesis("synthesis:\n  scale: {track: 0.5, wheelbase: 0.05, camber: 0.3}\n"),
            "missing required key 'toe'", 1},
        BadSynthesis{
            "envelope min > max", "--quiet",
            PaperWithSynthesis(
                "synthesis:\n  scale: {track: 0.5, wheelbase: 0.05, camber: 0.3, toe: 0.05}\n"
                "  envelope:\n    toe_link.inner: {min: [-100, 350, 0], max: [-200, 250, -80]}\n"),
            "has min [-100, 350, 0] > max [-200, 250, -80]", 1},
        BadSynthesis{
            "envelope excludes the joint", "--quiet",
            PaperWithSynthesis(
                "synthesis:\n  scale: {track: 0.5, wheelbase: 0.05, camber: 0.3, toe: 0.05}\n"
                "  envelope:\n    lower_arm.front: {min: [0, 0, 0], max: [10, 10, 10]}\n"),
            "lies 297.71 mm outside its envelope", 1},
        BadSynthesis{"iteration limit", kPaper + " --solver ceres --max-iterations 1 --quiet", "",
                     "fit_failed: ceres on fit:lower_arm.rear: iteration_limit", 4},
        BadSynthesis{"ipopt iteration limit", kPaper + " --solver ipopt --max-iterations 2 --quiet",
                     "", "ipopt: fit_failed: ipopt on fit:lower_arm.rear: iteration_limit", 4},
        BadSynthesis{"unknown solver", kPaper + " --solver simplex", "", "simplex", 2},
        BadSynthesis{"bad scale option", kPaper + " --scale 0.5,0.5", "",
                     "--scale needs four numbers", 2}));

}  // namespace
}  // namespace suspopt

// End-to-end tests of `suspopt optimize`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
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
  const auto r = RunCli("optimize " + testing::ExamplePath("paper_3link_rear.yaml") +
                            " --quiet --report " + report + " --out " + out,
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

}  // namespace
}  // namespace suspopt

// `mpirun -np 2 suspopt bench`: the pairs spread over two processes give the records of the
// single-process study, apart from times and host names.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

namespace suspopt {
namespace {

using testing::RunCli;
using testing::Scratch;

// Open MPI refuses to start as root without these; the CI runs as root.
const std::string kMpirun = std::string(SUSPOPT_MPIEXEC) +
                            " --allow-run-as-root --oversubscribe --mca btl self,vader -np 2 ";

TEST(CliBenchMpiTest, TwoProcessesGiveTheSingleProcessResults) {
  const std::string dir = Scratch();
  const std::string study =
      "bench --suite nist --filter Misra --solvers ipopt,nlopt-slsqp,ceres --quiet --out ";
  const auto single = RunCli(study + dir + "/single", dir);
  ASSERT_EQ(single.exit_code, 0) << single.stderr_text;
  const auto spread =
      testing::RunShell(kMpirun + SUSPOPT_CLI + " " + study + dir + "/spread", dir + "/stderr.txt");
  ASSERT_EQ(spread.exit_code, 0) << spread.stdout_text << spread.stderr_text;
  EXPECT_NE(spread.stdout_text.find("on 2 processes"), std::string::npos) << spread.stdout_text;
  const nlohmann::json a = nlohmann::json::parse(testing::ReadFile(dir + "/single/results.json"));
  const nlohmann::json b = nlohmann::json::parse(testing::ReadFile(dir + "/spread/results.json"));
  ASSERT_EQ(a["runs"].size(), b["runs"].size());
  ASSERT_EQ(a["runs"].size(), 24u);  // Misra1a-d × 2 starts × 3 solvers
  for (std::size_t i = 0; i < a["runs"].size(); ++i) {
    nlohmann::json x = a["runs"][i], y = b["runs"][i];
    x.erase("time_s");
    y.erase("time_s");
    EXPECT_EQ(x, y) << "run " << i;
  }
  EXPECT_EQ(b["provenance"]["processes"]["count"], 2);
  EXPECT_EQ(b["provenance"]["processes"]["hosts"].size(), 2u);
  EXPECT_EQ(a["provenance"]["processes"]["count"], 1);
  // The same check as a user would make it.
  const auto compare =
      RunCli("bench compare " + dir + "/single " + dir + "/spread --quality-only", dir);
  EXPECT_EQ(compare.exit_code, 0);
  EXPECT_NE(compare.stdout_text.find("24 runs compared, 0 changes, 0 losses"), std::string::npos)
      << compare.stdout_text;
}

}  // namespace
}  // namespace suspopt

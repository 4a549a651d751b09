// `mpirun -np 2 suspopt bench`: the pairs spread over two processes give the records of the
// single-process study, apart from times and host names; a rank that fails, or runs another study,
// ends the job with one line in bounded time.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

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

// Rank 0 runs a study of Misra1a by ceres and nlopt-slsqp, rank 1 its `rank1` options (MPMD: one
// command line per rank); -q keeps mpirun's own banners about the non-zero exit off stderr. At
// most 30 s, then killed.
struct Divided {
  const char* label;
  std::string rank1;
  int exit_code;
  std::string message;
};

void PrintTo(const Divided& d, std::ostream* os) { *os << d.label; }

class DividedJobTest : public ::testing::TestWithParam<Divided> {};

TEST_P(DividedJobTest, EndsWithOneLineInBoundedTime) {
  const Divided& d = GetParam();
  const std::string dir = Scratch();
  const std::string bench =
      std::string(SUSPOPT_CLI) + " bench --suite nist --quiet --out " + dir + "/study ";
  const std::string mpirun = std::string(SUSPOPT_MPIEXEC) +
                             " -q --allow-run-as-root --oversubscribe --mca btl self,vader ";
  const auto started = std::chrono::steady_clock::now();
  const auto r = testing::RunShell("timeout -s KILL 30 " + mpirun + "-np 1 " + bench +
                                       "--filter Misra1a --solvers ceres,nlopt-slsqp : -np 1 " +
                                       bench + d.rank1,
                                   dir + "/stderr.txt");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  EXPECT_LT(seconds, 30.0);
  EXPECT_EQ(r.exit_code, d.exit_code) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find(d.message), std::string::npos) << r.stderr_text;
  EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  EXPECT_EQ(r.stdout_text, "");
  EXPECT_FALSE(std::filesystem::exists(dir + "/study/results.json"));
}

INSTANTIATE_TEST_SUITE_P(
    Table, DividedJobTest,
    ::testing::Values(
        Divided{"rank 1 names an unknown solver", "--filter Misra1a --solvers foo", 2,
                "suspopt: rank 1 of 2: --solvers: unknown solver 'foo'"},
        Divided{"rank 1 has no data",
                "--filter Misra1a --solvers ceres,nlopt-slsqp --data missing_dir", 1,
                "suspopt: rank 1 of 2: no NIST data in missing_dir"},
        Divided{"rank 1 has another iteration limit",
                "--filter Misra1a --solvers ceres,nlopt-slsqp --max-iterations 1", 2,
                "suspopt: rank 1 of 2 runs another study than rank 0: its --max-iterations is 1, "
                "rank 0's 0"},
        Divided{
            "rank 1 has other solvers", "--filter Misra1a --solvers ceres", 2,
            "suspopt: rank 1 of 2 runs another study than rank 0: its --solvers is [\"ceres\"], "
            "rank 0's [\"ceres\",\"nlopt-slsqp\"]"},
        Divided{"rank 1 has other cases", "--filter Misra --solvers ceres,nlopt-slsqp", 2,
                "suspopt: rank 1 of 2 runs another study than rank 0: its --filter is \"Misra\", "
                "rank 0's \"Misra1a\""}));

}  // namespace
}  // namespace suspopt

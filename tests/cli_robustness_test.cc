// End-to-end tests of the tool against hostile input (README "Robustness and security"): one table
// per class of defect. Every case checks the exit status, that stderr is the one expected line,
// and that nothing appears outside the test's own directory (the payloads aim at marker files
// elsewhere) and nothing is left in it but the expected files.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "cli_case_table.h"
#include "cli_test_support.h"
#include "test_support.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;
using testing::Case;
using testing::Check;
using testing::Listing;
using testing::Marker;
using testing::ReadFile;
using testing::Scratch;
using testing::Shell;
using testing::WriteFile;
using testing::YamlQuoted;

const std::string kPaper = ReadFile(testing::ExamplePath("paper_3link_rear.yaml"));

// --- 1. Names: validated on input, quoted on output -------------------------------------------

std::string WithName(const std::string& name) {
  return testing::Replaced(kPaper, "name: paper-3link-rear", "name: " + YamlQuoted(name));
}

class HostileNameTest : public ::testing::TestWithParam<Case> {};
TEST_P(HostileNameTest, IsRefusedOrQuoted) { Check(GetParam()); }

const std::string kSynthesizeAll =
    "$S synthesize mech.yaml --quiet --plot p.svg --out r.yaml --report r.json";
const std::set<std::string> kSynthesisFiles = {"p.svg", "p.png", "p.gp", "r.yaml", "r.json"};

INSTANTIATE_TEST_SUITE_P(
    Table, HostileNameTest,
    ::testing::Values(
        Case{"newline and gnuplot shell escape",
             WithName("x\n!touch " + Marker()),
             kSynthesizeAll,
             1,
             "mech.yaml:15: name: the mechanism name 'x\\n!touch",
             {}},
        Case{"newline adding YAML keys",
             WithName("x\ntravel: {from: 0, to: 1, step: 1}"),
             kSynthesizeAll,
             1,
             "contains a control character",
             {}},
        Case{"terminal escape",
             WithName("x\x1b[2J"),
             kSynthesizeAll,
             1,
             "'x\\x1B[2J' contains a control character",
             {}},
        Case{"quote and system()", WithName("x' . system('touch " + Marker() + "') . '"),
             kSynthesizeAll, 0, "", kSynthesisFiles},
        Case{"double quote and system()", WithName("x\" . system(\"touch " + Marker() + "\") . \""),
             kSynthesizeAll, 0, "", kSynthesisFiles},
        Case{"backticks and $()", WithName("`touch " + Marker() + "` $(touch " + Marker() + ")"),
             kSynthesizeAll, 0, "", kSynthesisFiles},
        Case{"enhanced-text and YAML specials", WithName("a_b^c{d}@&~ #: - ! * & % |"),
             kSynthesizeAll, 0, "", kSynthesisFiles},
        Case{"too long",
             WithName(std::string(129, 'n')),
             kSynthesizeAll,
             1,
             "129 bytes long, more than the limit of 128",
             {}},
        Case{"link name with newline",
             testing::Replaced(kPaper, "name: toe_link",
                               "name: " + YamlQuoted("toe\n!touch " + Marker())),
             kSynthesizeAll,
             1,
             "contains '\\n'",
             {}},
        Case{"joint name with a quote",
             testing::Replaced(kPaper, "{inner: [", "{\"in'ner\": ["),
             kSynthesizeAll,
             1,
             "contains '''",
             {}},
        Case{"carrier point with a space",
             testing::Replaced(testing::Replaced(kPaper, "  toe_link_outer:", "  \"toe link\":"),
                               "carrier: [toe_link_outer]", "carrier: [\"toe link\"]"),
             kSynthesizeAll,
             1,
             "contains ' '",
             {}}));

// Accepted names come back exactly: the result file reloads with the same name, the report holds
// it, and the plot script holds it only inside gnuplot string literals.
TEST(HostileNameTest, AcceptedNamesRoundTripExactly) {
  const std::string name = "x' . system('touch " + Marker() + "') . \" `id` $(id) {/Symbol a}";
  const std::string dir = Scratch();
  WriteFile(dir + "/mech.yaml", WithName(name));
  ASSERT_EQ(Shell(kSynthesizeAll, dir).exit_code, 0);
  const auto analysis = Shell("$S analyze r.yaml --quiet --out a.json", dir);
  ASSERT_EQ(analysis.exit_code, 0) << analysis.stderr_text;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir + "/a.json"))["mechanism"], name);
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir + "/r.json"))["mechanism"], name);
  const std::string script = ReadFile(dir + "/p.gp");
  EXPECT_NE(script.find("'x'' . system(''touch"), std::string::npos);
  EXPECT_NE(script.find("\\{/Symbol a\\}"), std::string::npos);
  EXPECT_EQ(script.find("set output"), std::string::npos);
  EXPECT_FALSE(fs::exists(Marker()));
}

// --- 2. Write errors ----------------------------------------------------------------------------

class WriteErrorTest : public ::testing::TestWithParam<Case> {};
TEST_P(WriteErrorTest, ExitsOneWithThePathAndTheSystemError) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Table, WriteErrorTest,
    ::testing::Values(Case{"analyze --out /dev/full",
                           kPaper,
                           "$S analyze mech.yaml --quiet --out /dev/full",
                           1,
                           "/dev/full: cannot write: No space left on device",
                           {}},
                      Case{"analyze --out in a missing directory makes it",
                           kPaper,
                           "$S analyze mech.yaml --quiet --out missing/a.csv",
                           0,
                           "",
                           {"missing"}},
                      Case{"analyze --out below a file",
                           kPaper,
                           "$S analyze mech.yaml --quiet --out mech.yaml/a.csv",
                           1,
                           "mech.yaml/a.csv: cannot write: Not a directory",
                           {}},
                      Case{"synthesize --out /dev/full",
                           kPaper,
                           "$S synthesize mech.yaml --quiet --out /dev/full",
                           1,
                           "/dev/full: cannot write: No space left on device",
                           {}},
                      Case{"synthesize --report /dev/full",
                           kPaper,
                           "$S synthesize mech.yaml --quiet --report /dev/full",
                           1,
                           "/dev/full: cannot write: No space left on device",
                           {}},
                      Case{"synthesize --plot into a missing directory makes it",
                           kPaper,
                           "$S synthesize mech.yaml --quiet --plot missing/p.svg",
                           0,
                           "",
                           {"missing"}},
                      Case{"full standard output",
                           kPaper,
                           "$S analyze mech.yaml > /dev/full",
                           1,
                           "cannot write to standard output: No space left on device",
                           {}},
                      Case{"closed standard output",
                           kPaper,
                           "$S analyze mech.yaml >&-",
                           1,
                           "cannot write to standard output: Bad file descriptor",
                           {}},
                      Case{"closed standard output does not capture an output file",
                           kPaper,
                           "$S analyze mech.yaml --out a.csv >&-",
                           1,
                           "cannot write to standard output",
                           {"a.csv"}},
                      Case{"bench into a file, not a directory",
                           kPaper,
                           "$S bench --suite hs --solvers ipopt --quiet --out mech.yaml/study",
                           1,
                           "mech.yaml/study: cannot write: Not a directory",
                           {}}));

// A read-only directory stops a study before its runs. As root, permissions do not bind: the
// directory is then a read-only bind mount in a mount namespace of its own.
TEST(WriteErrorTest, BenchChecksItsDirectoryBeforeTheRuns) {
  const std::string dir = Scratch();
  const std::string study = dir + "/readonly";
  fs::create_directories(study);
  std::string command = "$S bench --suite hs --solvers ipopt --quiet --out readonly";
  if (geteuid() == 0) {
    if (std::system("unshare -m true 2>/dev/null") != 0) GTEST_SKIP() << "no mount namespace";
    command =
        "unshare -m sh -c 'mount --bind -o ro readonly readonly && exec \"$S\" bench "
        "--suite hs --solvers ipopt --quiet --out readonly'";
  } else {
    fs::permissions(study, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const auto r = Shell(command, dir);
  EXPECT_EQ(r.exit_code, 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("readonly: cannot write:"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(r.stdout_text, "");  // no summary: no run happened
  EXPECT_TRUE(fs::is_empty(study));
  fs::permissions(study, fs::perms::owner_all);
}

// --- 3. Atomic outputs and colliding paths ------------------------------------------------------

class OutputPathTest : public ::testing::TestWithParam<Case> {};
TEST_P(OutputPathTest, IsRefusedWithStatusTwo) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Table, OutputPathTest,
    ::testing::Values(
        Case{"analyze --out the input",
             kPaper,
             "$S analyze mech.yaml --out mech.yaml",
             2,
             "output 'mech.yaml' is the input file",
             {}},
        Case{"the input through another path",
             kPaper,
             "$S analyze mech.yaml --out ./sub/../mech.yaml",
             2,
             "is the input file",
             {}},
        Case{"the input through a link",
             kPaper,
             "ln -s mech.yaml link.yaml && $S synthesize link.yaml --out mech.yaml",
             2,
             "is the input file",
             {"link.yaml"}},
        Case{"report and result the same file",
             kPaper,
             "$S synthesize mech.yaml --out r.yaml --report r.yaml",
             2,
             "outputs 'r.yaml' and 'r.yaml' are the same file",
             {}},
        Case{"plot over the result",
             kPaper,
             "$S synthesize mech.yaml --out p.svg --plot p.svg",
             2,
             "are the same file",
             {}},
        Case{"two solvers, one derived path each, over the input",
             kPaper,
             "cp mech.yaml r.lls.yaml && $S synthesize r.lls.yaml --solver lls,ceres --out r.yaml",
             2,
             "is the input file",
             {"r.lls.yaml"}},
        Case{"control character in an output path",
             kPaper,
             "$S analyze mech.yaml --out \"$(printf 'a\\nb.csv')\"",
             2,
             "contains a control character",
             {}}));

// A failed run leaves the previous result in place: here the disk is full (a 64 kB tmpfs in a
// mount namespace of its own, filled), and the old file keeps its content whole.
TEST(AtomicOutputTest, AFullDiskLeavesThePreviousResult) {
  if (geteuid() != 0 || std::system("unshare -m true 2>/dev/null") != 0) {
    GTEST_SKIP() << "needs root and mount namespaces for a small tmpfs";
  }
  const std::string dir = Scratch();
  WriteFile(dir + "/mech.yaml", kPaper);
  fs::create_directories(dir + "/disk");
  const auto r = Shell(
      "unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs disk && echo previous > disk/a.csv && "
      "(head -c 1000000 /dev/zero > disk/fill 2>/dev/null; true) && \"$S\" analyze mech.yaml "
      "--quiet --out disk/a.csv; status=$?; cat disk/a.csv; ls -a disk; exit $status'",
      dir);
  EXPECT_EQ(r.exit_code, 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("disk/a.csv: cannot write: No space left on device"),
            std::string::npos)
      << r.stderr_text;
  EXPECT_EQ(r.stdout_text, "previous\n.\n..\na.csv\nfill\n");  // no temporary file left
}

TEST(AtomicOutputTest, ARunKilledWhileWritingNeverLeavesATruncatedFile) {
  // The output replaces the old file by rename: another inode, never the old one truncated.
  const std::string dir = Scratch();
  WriteFile(dir + "/mech.yaml", kPaper);
  WriteFile(dir + "/a.csv", "previous\n");
  const auto before = fs::status(dir + "/a.csv");
  struct stat old_info {};
  stat((dir + "/a.csv").c_str(), &old_info);
  ASSERT_EQ(Shell("$S analyze mech.yaml --quiet --out a.csv", dir).exit_code, 0);
  struct stat new_info {};
  stat((dir + "/a.csv").c_str(), &new_info);
  EXPECT_NE(old_info.st_ino, new_info.st_ino);
  EXPECT_EQ(ReadFile(dir + "/a.csv").rfind("travel_mm,", 0), 0u);
  EXPECT_EQ(before.permissions(), fs::status(dir + "/a.csv").permissions());
  EXPECT_EQ(Listing(dir), (std::set<std::string>{"a.csv", "mech.yaml"}));
}

// --- 4. The reader refuses what is not a mechanism ----------------------------------------------

class ReaderTest : public ::testing::TestWithParam<Case> {};
TEST_P(ReaderTest, ExitsOneWithFileLineAndKey) { Check(GetParam()); }

const std::string kAnalyze = "$S analyze mech.yaml --quiet";

INSTANTIATE_TEST_SUITE_P(
    Table, ReaderTest,
    ::testing::Values(
        Case{"second document after ---",
             kPaper + "---\nname: other\n",
             kAnalyze,
             1,
             "mech.yaml:44: a second YAML document",
             {}},
        Case{"garbage after ...",
             kPaper + "...\ngarbage\n",
             kAnalyze,
             1,
             "a second YAML document",
             {}},
        Case{"overlong UTF-8",
             testing::Replaced(kPaper, "# Case study", "# Case \xC0\xAF study"),
             kAnalyze,
             1,
             "mech.yaml:2: not UTF-8 text",
             {}},
        Case{"encoded surrogate",
             testing::Replaced(kPaper, "(assumed)", "(\xED\xA0\x80)"),
             kAnalyze,
             1,
             "mech.yaml:18: not UTF-8 text",
             {}},
        Case{"above U+10FFFF",
             testing::Replaced(kPaper, "(assumed)", "(\xF4\x90\x80\x80)"),
             kAnalyze,
             1,
             "not UTF-8 text",
             {}},
        Case{"quoted number",
             testing::Replaced(kPaper, "radius: 260.0", "radius: \"260\""),
             kAnalyze,
             1,
             "mech.yaml:20: wheel.radius: expected a number, got the string '260'",
             {}},
        Case{"dotted link name",
             testing::Replaced(kPaper, "name: lower_arm", "name: lower.arm"),
             kAnalyze,
             1,
             "mech.yaml:27: links[0].name: the name 'lower.arm' contains '.'",
             {}},
        Case{"dotted joint name",
             testing::Replaced(kPaper, "{rear: [-158.54", "{arm.rear: [-158.54"),
             kAnalyze,
             1,
             "links.lower_arm.chassis: the name 'arm.rear' contains '.'",
             {}},
        Case{"empty joint name",
             testing::Replaced(kPaper, "{inner: [", "{\"\": ["),
             kAnalyze,
             1,
             "links.toe_link.chassis: the name is empty",
             {}},
        Case{"wheel radius 1e300",
             testing::Replaced(kPaper, "radius: 260.0", "radius: 1e300"),
             kAnalyze,
             1,
             "mech.yaml:20: wheel.radius: wheel radius 1e+300 mm is outside (0, 10000] mm",
             {}},
        Case{"coordinate beyond 1e5 mm",
             testing::Replaced(kPaper, "[0.0, 600.0, 0.0]", "[0.0, 6e5, 0.0]"),
             kAnalyze,
             1,
             "wheel.center: coordinate 600000 is beyond the plausible limit",
             {}},
        Case{"directory as input",
             "",
             "mkdir d.yaml && $S analyze d.yaml",
             1,
             "d.yaml: is a directory, not a mechanism file",
             {"d.yaml"}},
        Case{"missing file",
             "",
             "$S analyze none.yaml",
             1,
             "none.yaml: cannot open the mechanism file: No such file or directory",
             {}}));

// --- 5. Bounded parsing -------------------------------------------------------------------------

class BoundedParsingTest : public ::testing::TestWithParam<Case> {};
TEST_P(BoundedParsingTest, EndsQuicklyWithAClearError) { Check(GetParam()); }

std::string ManyCarrierPoints(int count, bool duplicate_last) {
  std::string points;
  for (int k = 0; k < count; ++k) {
    points += "  extra_" + std::to_string(duplicate_last && k == count - 1 ? 0 : k) +
              ": [1.0, 500.0, 1.0]\n";
  }
  return testing::Replaced(kPaper, "carrier:                            #",
                           "carrier:\n" + points + "#");
}

INSTANTIATE_TEST_SUITE_P(
    Table, BoundedParsingTest,
    ::testing::Values(
        Case{"100 000 keys, the last one twice",
             ManyCarrierPoints(100000, true),
             kAnalyze,
             1,
             "mech.yaml:100021: carrier.extra_0: key appears twice",
             {}},
        Case{"100 000 keys, all valid", ManyCarrierPoints(100000, false), kAnalyze, 0, "", {}},
        Case{"/dev/zero",
             "",
             "$S analyze /dev/zero",
             1,
             "/dev/zero: is a character device, not a mechanism file",
             {}},
        Case{"a named pipe without a writer",
             "",
             "mkfifo pipe.yaml && $S analyze pipe.yaml",
             1,
             "pipe.yaml: is a named pipe, not a mechanism file",
             {"pipe.yaml"}},
        Case{"standard input",
             "",
             "$S analyze /dev/stdin < /dev/null",
             1,
             "/dev/stdin: is a character device, not a mechanism file",
             {}},
        Case{"17 MiB of comments",
             "",
             "head -c 17825792 /dev/zero | tr '\\0' '#' > big.yaml; $S analyze big.yaml",
             1,
             "big.yaml: larger than 16 MiB",
             {"big.yaml"}},
        Case{"deep nesting",
             "name: " + std::string(100000, '[') + std::string(100000, ']'),
             kAnalyze,
             1,
             "mech.yaml:1: nested 500 levels deep, beyond yaml-cpp's limit",
             {}}));

// --- 6. Options ---------------------------------------------------------------------------------

class OptionTest : public ::testing::TestWithParam<Case> {};
TEST_P(OptionTest, ExitsTwoWithOneLine) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Table, OptionTest,
    ::testing::Values(
        Case{"--tolerance nan",
             kPaper,
             "$S analyze mech.yaml --tolerance nan",
             2,
             "--tolerance: expected a finite number, got 'nan'",
             {}},
        Case{"--tolerance inf",
             kPaper,
             "$S analyze mech.yaml --tolerance inf",
             2,
             "expected a finite number",
             {}},
        Case{"--tolerance 0",
             kPaper,
             "$S analyze mech.yaml --tolerance 0",
             2,
             "the value 0 is outside (0, 1]",
             {}},
        Case{"--every -1", kPaper, "$S analyze mech.yaml --every -1", 2, "is outside", {}},
        Case{"--travel empty",
             kPaper,
             "$S analyze mech.yaml --travel ''",
             2,
             "--travel: '': expected FROM:TO:STEP",
             {}},
        Case{"--travel malformed",
             kPaper,
             "$S analyze mech.yaml --travel=1:2",
             2,
             "expected FROM:TO:STEP",
             {}},
        Case{"--travel nan",
             kPaper,
             "$S analyze mech.yaml --travel=nan:1:1",
             2,
             "with finite numbers",
             {}},
        Case{"--travel zero step",
             kPaper,
             "$S analyze mech.yaml --travel=-1:1:0",
             2,
             "travel step must be positive",
             {}},
        Case{"--max-move nan",
             kPaper,
             "$S synthesize mech.yaml --max-move nan",
             2,
             "--max-move: expected a finite number",
             {}},
        Case{"--scale nan",
             kPaper,
             "$S synthesize mech.yaml --scale nan,1,1,1",
             2,
             "--scale: expected a finite number",
             {}},
        Case{"--scale above 1",
             kPaper,
             "$S synthesize mech.yaml --scale 0.5,2,1,1",
             2,
             "the value 2 is outside [0, 1]",
             {}},
        Case{"--max-iterations 0",
             kPaper,
             "$S synthesize mech.yaml --max-iterations 0",
             2,
             "--max-iterations",
             {}},
        Case{"--time-limit nan",
             "",
             "$S bench --time-limit nan --out s",
             2,
             "--time-limit: expected a finite number",
             {}},
        Case{"--time-limit -1", "", "$S bench --time-limit -1 --out s", 2, "is outside", {}},
        Case{"--repeat 0", "", "$S bench --repeat 0 --out s", 2, "--repeat", {}},
        Case{"unknown solver",
             "",
             "$S bench --solvers simplex --out s",
             2,
             "--solvers: unknown solver 'simplex'",
             {}}));

// --- 7. No orphaned runs ------------------------------------------------------------------------

std::vector<pid_t> ChildrenOf(pid_t pid) {
  std::vector<pid_t> children;
  std::istringstream in(
      ReadFile("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children"));
  for (pid_t child; in >> child;) children.push_back(child);
  return children;
}

TEST(OrphanTest, KillingBenchEndsItsRun) {
  const std::string dir = Scratch();
  const pid_t bench = fork();
  ASSERT_GE(bench, 0);
  if (bench == 0) {
    // A study whose first run takes long (a stochastic global method, time limit 300 s).
    execl(SUSPOPT_CLI, SUSPOPT_CLI, "bench", "--suite", "suspension", "--solvers", "nlopt-isres",
          "--time-limit", "300", "--quiet", "--out", (dir + "/study").c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::vector<pid_t> runs;
  for (int k = 0; k < 200 && runs.empty(); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    runs = ChildrenOf(bench);
  }
  ASSERT_FALSE(runs.empty()) << "bench started no run";
  kill(bench, SIGKILL);
  waitpid(bench, nullptr, 0);
  bool ended = false;
  for (int k = 0; k < 100 && !ended; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ended = testing::ProcessEnded(runs.front());
  }
  EXPECT_TRUE(ended) << "run " << runs.front() << " outlived its parent";
  if (!ended) kill(runs.front(), SIGKILL);
}

}  // namespace
}  // namespace suspopt

// End-to-end tests of what the commands write (docs/robustness.md "Outputs"): no input is an
// output's victim (an axle's right corner, a sweep table, measured curves, an import's side
// files), every output is checked before the first is written, a run's files land together or
// not at all, and a signal during a write leaves no temporary and no mix of two runs.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli_case_table.h"
#include "cli_test_support.h"
#include "core/io/mechanism_file.h"
#include "core/kinematics/axle_design.h"
#include "test_support.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;
using testing::Case;
using testing::Check;
using testing::ReadFile;
using testing::Scratch;

const std::string kAxle = ReadFile(testing::ExamplePath("pushrod_axle.yaml"));
const std::string kPeer = std::string(SUSPOPT_TEST_DATA_DIR) + "/suspension_explorer/";

// The pushrod axle with an explicit right corner in `right` (its left file and its right file).
std::pair<std::string, std::string> ExplicitAxle(const std::string& right) {
  const AxleDesign design =
      WithExplicitRight(LoadAxleDesign(testing::ExamplePath("pushrod_axle.yaml")), right);
  return {MechanismFileText(design.left), MechanismFileText(*design.right)};
}
const auto [kLeft, kRight] = ExplicitAxle("car.right.yaml");

// A bump table of the axle (the sweep and measured curves of the cases below).
const std::string kTable =
    "travel_mm_left,travel_mm_right,rack_mm,camber_deg_left\n-10,-10,0,0.5\n0,0,0,0.8\n10,10,0,0."
    "9\n";

// Runs `command` and fails (a second line on stderr) when `file` changed.
std::string Keeps(const std::string& file, const std::string& command) {
  return "cp " + file + " .kept; " + command + "; s=$?; cmp -s " + file +
         " .kept || echo CHANGED >&2; rm .kept; exit $s";
}

const std::string kTarget = " --target bump:camber_deg_left=initial --max-iterations 1 --quiet";

class AxleInputTest : public ::testing::TestWithParam<Case> {};
TEST_P(AxleInputTest, IsNeverAnOutput) { Check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(
    Table, AxleInputTest,
    ::testing::Values(
        Case{"analyze: the sweep table as --out",
             kAxle,
             Keeps("m.csv", "$S analyze mech.yaml --sweep m.csv --out m.csv --quiet"),
             2,
             "output 'm.csv' is the input file 'm.csv'",
             {},
             {{"m.csv", kTable}}},
        Case{"analyze: the right corner as --out",
             kLeft,
             Keeps("car.right.yaml", "$S analyze mech.yaml --sweep bump --out car.right.yaml"),
             2,
             "output 'car.right.yaml' is the input file 'car.right.yaml'",
             {},
             {{"car.right.yaml", kRight}}},
        Case{"optimize: the right corner as --out",
             kLeft,
             Keeps("car.right.yaml", "$S optimize mech.yaml --out car.right.yaml" + kTarget),
             2,
             "output 'car.right.yaml' is the input file 'car.right.yaml'",
             {},
             {{"car.right.yaml", kRight}}},
        Case{"optimize: the right corner as --report",
             kLeft,
             Keeps("car.right.yaml", "$S optimize mech.yaml --report car.right.yaml" + kTarget),
             2,
             "output 'car.right.yaml' is the input file 'car.right.yaml'",
             {},
             {{"car.right.yaml", kRight}}},
        Case{"identify: the right corner as --out",
             kLeft,
             Keeps("car.right.yaml",
                   "$S identify mech.yaml --curves m.csv --out car.right.yaml --quiet"),
             2,
             "output 'car.right.yaml' is the input file 'car.right.yaml'",
             {},
             {{"car.right.yaml", kRight}, {"m.csv", kTable}}},
        Case{"identify: the curves as --report",
             kAxle,
             Keeps("m.csv", "$S identify mech.yaml --curves m.csv --report m.csv --quiet"),
             2,
             "output 'm.csv' is the input file 'm.csv'",
             {},
             {{"m.csv", kTable}}},
        Case{"pareto --export: a design's right file is the axle's",
             "",
             Keeps("f/design_0.right.yaml",
                   "$S pareto f/a.yaml --target bump:camber_deg_left=initial,"
                   "bump:toe_deg_left=initial --population 8 --generations 1 --export 0 "
                   "--out f --quiet"),
             2,
             "output 'f/design_0.right.yaml' is the input file 'f/design_0.right.yaml'",
             {},
             {{"f/a.yaml", ExplicitAxle("design_0.right.yaml").first},
              {"f/design_0.right.yaml", kRight}}},
        Case{"pareto: the current directory as --out",
             kAxle,
             "$S pareto mech.yaml --target bump:camber_deg_left=initial,bump:toe_deg_left=initial "
             "--out . --quiet",
             2,
             "--out .: a run replaces its directory whole",
             {}},
        Case{"right: above the axle's directory",
             testing::Replaced(kLeft, "right: car.right.yaml", "right: ../car.right.yaml"),
             "$S analyze mech.yaml --sweep bump --quiet",
             1,
             "mech.yaml:49: axle.right: expected mirror or the path of the right corner's file "
             "relative to this file's directory and inside it",
             {}},
        Case{"right: an absolute path",
             testing::Replaced(kLeft, "right: car.right.yaml", "right: /etc/passwd"),
             "$S analyze mech.yaml --sweep bump --quiet",
             1,
             "got '/etc/passwd'",
             {}},
        Case{"right: a named pipe",
             testing::Replaced(kLeft, "right: car.right.yaml", "right: pipe.yaml"),
             "mkfifo pipe.yaml && $S analyze mech.yaml --sweep bump --quiet",
             1,
             "pipe.yaml: is a named pipe, not a mechanism file",
             {"pipe.yaml"}}));

class ImportOutputTest : public ::testing::TestWithParam<Case> {};
TEST_P(ImportOutputTest, IsCheckedBeforeAnythingIsWritten) { Check(GetParam()); }

const std::string kPeerAxle = ReadFile(kPeer + "explicit_axle.yaml");
const std::string kPeerSweep = ReadFile(kPeer + "axle_roll_sweep.yaml");

INSTANTIATE_TEST_SUITE_P(
    Table, ImportOutputTest,
    ::testing::Values(
        Case{"the right corner's file is the peer's geometry",
             "",
             Keeps("g.right.yaml", "$S import suspension-explorer g.right.yaml --out g.yaml"),
             2,
             "output 'g.right.yaml' is the input file 'g.right.yaml'",
             {},
             {{"g.right.yaml", kPeerAxle}}},
        Case{"the sweep table is the peer's sweep",
             "",
             Keeps("out.sweep.csv",
                   "$S import suspension-explorer g.yaml --sweep out.sweep.csv --out out.yaml"),
             2,
             "output 'out.sweep.csv' is the input file 'out.sweep.csv'",
             {},
             {{"g.yaml", kPeerAxle}, {"out.sweep.csv", kPeerSweep}}},
        Case{"--out a new directory",
             "",
             "$S import suspension-explorer g.yaml --out newdir/",
             1,
             "newdir/: cannot write: Is a directory",
             {},
             {{"g.yaml", kPeerAxle}}},
        Case{"--out an existing directory",
             "",
             "mkdir taken && $S import suspension-explorer g.yaml --sweep s.yaml --out taken",
             1,
             "taken: cannot write: Is a directory",
             {"taken"},
             {{"g.yaml", kPeerAxle}, {"s.yaml", kPeerSweep}}},
        Case{"a read-only right corner's file: nothing written",
             "",
             "touch out.right.yaml && chmod 444 out.right.yaml && "
             "$S import suspension-explorer g.yaml --sweep s.yaml --out out.yaml",
             1,
             "out.right.yaml: cannot write: Permission denied",
             {"out.right.yaml"},
             {{"g.yaml", kPeerAxle}, {"s.yaml", kPeerSweep}}},
        Case{"--out under a file",
             "",
             "touch out && $S import suspension-explorer g.yaml --sweep s.yaml --out out/x.yaml",
             1,
             "out/x.yaml: cannot write: Not a directory",
             {"out"},
             {{"g.yaml", kPeerAxle}, {"s.yaml", kPeerSweep}}}));

// --- Signals ------------------------------------------------------------------------------------

// Runs suspopt with `args` in `dir`, sends `signal` as soon as an entry whose name starts with
// `prefix` appears in `watched` (inotify: within microseconds of its creation), and returns the
// wait status. Fails the test when no such entry appears within 120 s.
int InterruptOnCreation(const std::vector<std::string>& args, const std::string& dir,
                        const std::string& watched, const std::string& prefix, int signal) {
  const int watch = inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
  EXPECT_GE(watch, 0);
  EXPECT_GE(inotify_add_watch(watch, watched.c_str(), IN_CREATE), 0);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    std::vector<char*> argv = {const_cast<char*>(SUSPOPT_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execv(SUSPOPT_CLI, argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool sent = false;
  while (!sent && std::chrono::steady_clock::now() < deadline) {
    pollfd ready{.fd = watch, .events = POLLIN, .revents = 0};
    if (poll(&ready, 1, 100) <= 0) continue;
    alignas(inotify_event) char buffer[4096];
    const ssize_t n = read(watch, buffer, sizeof buffer);
    for (ssize_t at = 0; at < n && !sent;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
      if (event->len > 0 && std::string(event->name).starts_with(prefix)) {
        kill(pid, signal);
        sent = true;
      }
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
    }
  }
  close(watch);
  EXPECT_TRUE(sent) << "no " << prefix << "* appeared in " << watched;
  if (!sent) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

std::vector<std::string> HiddenEntries(const std::string& dir) {
  std::vector<std::string> hidden;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(".")) hidden.push_back(name);
  }
  return hidden;
}

class InterruptedWriteTest : public ::testing::TestWithParam<int> {};

// A signal while a 20 MB table is written: the process ends by that signal, the earlier file is
// whole and no temporary stays beside it.
TEST_P(InterruptedWriteTest, LeavesTheEarlierFileAndNoTemporary) {
  const std::string dir = Scratch();
  fs::remove_all(dir);
  fs::create_directories(dir);
  testing::WriteFile(dir + "/a.csv", "earlier\n");
  const int status = InterruptOnCreation({"analyze", testing::ExamplePath("paper_3link_rear.yaml"),
                                          "--travel=-80:80:0.005", "--out", "a.csv", "--quiet"},
                                         dir, dir, ".a.csv.", GetParam());
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == GetParam()) << status;
  EXPECT_EQ(ReadFile(dir + "/a.csv"), "earlier\n");
  EXPECT_EQ(HiddenEntries(dir), std::vector<std::string>{});
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptedWriteTest, ::testing::Values(SIGINT, SIGTERM, SIGHUP));

const std::string kParetoTargets =
    "bump:coilover_motion_ratio_left=-0.6,bump:rocker_angle_deg_left=initial";
const std::string kParetoAxle = " --target " + kParetoTargets +
                                " --vary rockers --population 8 --generations 1 --polish none "
                                "--quiet";

// A scratch directory of its own, empty, holding the front of a run with two exported designs of
// an explicit right corner each (front.csv, pareto.json, the plot's 3 files, 4 design files).
std::string DirectoryWithAFront() {
  const std::string dir = Scratch();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto r =
      testing::RunCli("pareto " + testing::ExamplePath("pushrod_axle.yaml") + kParetoAxle +
                          " --sides free --export 0,1 --out " + dir + "/front",
                      dir);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  return dir;
}

// Every file of `dir` as its name and content, sorted.
std::vector<std::string> Contents(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    files.push_back(entry.path().filename().string() + "\n" + ReadFile(entry.path().string()));
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Ctrl-C while a front is written: front/ holds the earlier run whole (its designs, its
// pareto.json), nothing of the new one, and no staging directory stays beside it.
TEST(InterruptedParetoTest, LeavesTheEarlierRunWhole) {
  const std::string dir = DirectoryWithAFront();
  const std::vector<std::string> before = Contents(dir + "/front");
  ASSERT_EQ(before.size(), 9u);
  const int status = InterruptOnCreation(
      {"pareto", testing::ExamplePath("pushrod_axle.yaml"), "--target", kParetoTargets, "--vary",
       "rockers", "--population", "8", "--generations", "1", "--polish", "none", "--quiet", "--out",
       "front", "--seed", "7", "--export", "0"},
      dir, dir, ".front.", SIGINT);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) << status;
  EXPECT_EQ(Contents(dir + "/front"), before);
  EXPECT_EQ(HiddenEntries(dir), std::vector<std::string>{});
}

// A run replaces the earlier one whole: its right-corner designs go with it, and a file of the
// user's in the directory stays.
TEST(ParetoRunTest, ReplacesTheEarlierRunAndKeepsOtherFiles) {
  const std::string dir = DirectoryWithAFront();
  const std::string axle = testing::ExamplePath("pushrod_axle.yaml");
  ASSERT_TRUE(fs::exists(dir + "/front/design_1.right.yaml"));
  testing::WriteFile(dir + "/front/notes.txt", "mine\n");
  fs::create_directories(dir + "/front/sketches");
  testing::WriteFile(dir + "/front/sketches/a.txt", "also mine\n");
  const auto r =
      testing::RunCli("pareto " + axle + kParetoAxle + " --export 0 --out " + dir + "/front", dir);
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir + "/front")) {
    names.insert(entry.path().filename().string());
  }
  EXPECT_EQ(names, (std::set<std::string>{"front.csv", "pareto.json", "front.svg", "front.png",
                                          "front.gp", "design_0.yaml", "notes.txt", "sketches"}));
  EXPECT_EQ(ReadFile(dir + "/front/notes.txt"), "mine\n");
  EXPECT_EQ(ReadFile(dir + "/front/sketches/a.txt"), "also mine\n");
  EXPECT_EQ(HiddenEntries(dir), std::vector<std::string>{});
}

}  // namespace
}  // namespace suspopt

#include "solvers/internal/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "cli_test_support.h"

namespace suspopt {
namespace {

using testing::ReadFile;

TEST(ChildProcessTest, ReturnsTheWorkOutput) {
  const ChildOutcome outcome = RunInChild([] { return std::string("result"); }, 10.0);
  EXPECT_EQ(outcome.kind, ChildOutcome::Kind::kFinished);
  EXPECT_EQ(outcome.output, "result");
}

TEST(ChildProcessTest, TheParentKillsAChildPastTheLimit) {
  const auto started = std::chrono::steady_clock::now();
  const ChildOutcome outcome = RunInChild(
      [] {
        sleep(30);
        return std::string("late");
      },
      0.2);
  EXPECT_EQ(outcome.kind, ChildOutcome::Kind::kTimedOut);
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(10));
}

// A forked "parent" that runs RunInChild with a child that waits forever, limited to
// `time_limit_s`; returns both pids (child 0 when it did not report in 4 s).
struct Family {
  pid_t parent = 0;
  pid_t child = 0;
};

Family StartFamily(double time_limit_s) {
  const std::string pid_file = testing::Scratch() + "/child.pid";
  std::remove(pid_file.c_str());
  Family family;
  family.parent = fork();
  if (family.parent == 0) {
    RunInChild(
        [&] {
          std::ofstream(pid_file) << getpid() << "\n";
          while (true) pause();
          return std::string();
        },
        time_limit_s);
    _exit(0);
  }
  for (int k = 0; k < 200 && family.child == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string text = ReadFile(pid_file);
    if (!text.empty() && text.back() == '\n') family.child = std::stoi(text);
  }
  return family;
}

// Polls for at most `seconds` whether `pid` has ended.
bool EndsWithin(pid_t pid, double seconds) {
  for (int k = 0; k < static_cast<int>(seconds * 20); ++k) {
    if (testing::ProcessEnded(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return testing::ProcessEnded(pid);
}

// The parent is stopped (it cannot watch the clock): the child keeps the limit by itself.
TEST(ChildProcessTest, TheChildHoldsTheLimitWithoutItsParent) {
  const Family family = StartFamily(1.0);
  ASSERT_GT(family.parent, 0);
  ASSERT_GT(family.child, 0);
  kill(family.parent, SIGSTOP);
  const bool ended = EndsWithin(family.child, 5.0);  // the limit plus one second, with margin
  EXPECT_TRUE(ended) << "the child ran on past its limit";
  kill(family.parent, SIGKILL);
  waitpid(family.parent, nullptr, 0);
  if (!ended) kill(family.child, SIGKILL);
}

// kill -9 of the parent ends the child at once.
TEST(ChildProcessTest, TheChildDiesWithItsParent) {
  const Family family = StartFamily(3600.0);
  ASSERT_GT(family.parent, 0);
  ASSERT_GT(family.child, 0);
  kill(family.parent, SIGKILL);
  waitpid(family.parent, nullptr, 0);
  const bool ended = EndsWithin(family.child, 2.0);
  EXPECT_TRUE(ended);
  if (!ended) kill(family.child, SIGKILL);
}

}  // namespace
}  // namespace suspopt

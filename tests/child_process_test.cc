#include "solvers/child_process.h"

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

// The parent is stopped (it cannot watch the clock): the child keeps the limit by itself.
TEST(ChildProcessTest, TheChildHoldsTheLimitWithoutItsParent) {
  const std::string pid_file = testing::Scratch() + "/child.pid";
  std::remove(pid_file.c_str());
  const pid_t parent = fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    RunInChild(
        [&] {
          std::ofstream(pid_file) << getpid() << "\n";
          while (true) pause();
          return std::string();
        },
        1.0);
    _exit(0);
  }
  pid_t child = 0;
  for (int k = 0; k < 200 && child == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string text = ReadFile(pid_file);
    if (!text.empty() && text.back() == '\n') child = std::stoi(text);
  }
  ASSERT_GT(child, 0);
  kill(parent, SIGSTOP);
  bool ended = false;
  for (int k = 0; k < 100 && !ended; ++k) {  // the limit plus one second, with margin: 5 s
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ended = testing::ProcessEnded(child);
  }
  EXPECT_TRUE(ended) << "the child ran on past its limit";
  kill(parent, SIGKILL);
  waitpid(parent, nullptr, 0);
  if (!ended) kill(child, SIGKILL);
}

// kill -9 of the parent ends the child at once.
TEST(ChildProcessTest, TheChildDiesWithItsParent) {
  const std::string pid_file = testing::Scratch() + "/child.pid";
  std::remove(pid_file.c_str());
  const pid_t parent = fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    RunInChild(
        [&] {
          std::ofstream(pid_file) << getpid() << "\n";
          while (true) pause();
          return std::string();
        },
        3600.0);
    _exit(0);
  }
  pid_t child = 0;
  for (int k = 0; k < 200 && child == 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const std::string text = ReadFile(pid_file);
    if (!text.empty() && text.back() == '\n') child = std::stoi(text);
  }
  ASSERT_GT(child, 0);
  kill(parent, SIGKILL);
  waitpid(parent, nullptr, 0);
  bool ended = false;
  for (int k = 0; k < 40 && !ended; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ended = testing::ProcessEnded(child);
  }
  EXPECT_TRUE(ended);
  if (!ended) kill(child, SIGKILL);
}

}  // namespace
}  // namespace suspopt

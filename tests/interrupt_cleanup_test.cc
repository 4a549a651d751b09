#include "core/io/interrupt_cleanup.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_test_support.h"
#include "core/common/error.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;

// The test's own empty directory `name`.
std::string EmptyDirectory(const std::string& name) {
  const std::string dir = testing::Scratch() + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The signal that ended child `pid`, 0 when it exited.
int EndingSignal(pid_t pid) {
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, 0), pid);
  return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

// In a child: a temporary file and a staging directory with files in it, registered; then the
// signal. The child ends by that signal, and both are gone.
class InterruptCleanupTest : public ::testing::TestWithParam<int> {};

TEST_P(InterruptCleanupTest, RemovesWhatIsRegisteredAndEndsByTheSignal) {
  const std::string dir = EmptyDirectory("cleanup");
  const pid_t pid = fork();
  if (pid == 0) {
    InstallInterruptCleanup();
    int fd = -1;
    const PendingRemoval file = PendingRemoval::TemporaryFile(dir + "/.a.XXXXXX", "a", &fd);
    const PendingRemoval staging = PendingRemoval::TemporaryDirectory(dir + "/.d.XXXXXX", "d");
    for (const char* name : {"/front.csv", "/pareto.json", "/.front.csv.ABCDEF"}) {
      testing::WriteFile(staging.path() + name, "x");
    }
    raise(GetParam());
    _exit(0);  // not reached: the signal ends the process
  }
  EXPECT_EQ(EndingSignal(pid), GetParam());
  EXPECT_TRUE(fs::is_empty(dir));
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptCleanupTest, ::testing::Values(SIGINT, SIGTERM, SIGHUP));

// Unregistered paths stay: a write that renamed its temporary into place is not undone.
TEST(InterruptCleanupTest, LeavesWhatIsNoLongerRegistered) {
  const std::string dir = EmptyDirectory("kept");
  const pid_t pid = fork();
  if (pid == 0) {
    InstallInterruptCleanup();
    int fd = -1;
    std::string path;
    {
      const PendingRemoval file = PendingRemoval::TemporaryFile(dir + "/.a.XXXXXX", "a", &fd);
      path = file.path();
    }
    raise(SIGTERM);
    _exit(0);
  }
  EXPECT_EQ(EndingSignal(pid), SIGTERM);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// A child that inherited the table removes nothing of its parent's.
TEST(InterruptCleanupTest, AForkedChildLeavesItsParentsFiles) {
  const std::string dir = EmptyDirectory("parent");
  InstallInterruptCleanup();
  int fd = -1;
  const PendingRemoval file = PendingRemoval::TemporaryFile(dir + "/.a.XXXXXX", "a", &fd);
  close(fd);
  const pid_t pid = fork();
  if (pid == 0) {
    raise(SIGTERM);
    _exit(0);
  }
  EXPECT_EQ(EndingSignal(pid), SIGTERM);
  EXPECT_TRUE(fs::exists(file.path()));
  fs::remove(file.path());
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  signal(SIGHUP, SIG_DFL);
}

TEST(InterruptCleanupTest, AFailedCreationSaysWhichOutput) {
  int fd = -1;
  try {
    PendingRemoval::TemporaryFile("/proc/suspopt-none/.a.XXXXXX", "out/a.csv", &fd);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "out/a.csv: cannot write: No such file or directory");
  }
}

}  // namespace
}  // namespace suspopt

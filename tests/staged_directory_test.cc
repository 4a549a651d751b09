#include "core/io/staged_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "core/io/output_file.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::WriteFile;

std::set<std::string> Names(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

bool IsRun(std::string_view name) { return name.starts_with("run"); }

TEST(StagedDirectoryTest, ANewDirectoryAppearsWholeOnCommit) {
  const std::string parent = testing::Scratch() + "/new";
  fs::remove_all(parent);
  const std::string dir = parent + "/out";
  StagedDirectory staged(dir);
  WriteOutputFile(staged.path() + "/run.csv", "new");
  EXPECT_FALSE(fs::exists(dir));
  staged.Commit(IsRun);
  EXPECT_EQ(ReadFile(dir + "/run.csv"), "new");
  EXPECT_EQ(Names(parent), std::set<std::string>{"out"});
}

// The earlier run is replaced whole (its run2.csv goes although this run has none), what else the
// directory held stays, and nothing is left beside it.
TEST(StagedDirectoryTest, CommitReplacesTheEarlierRunAndKeepsTheRest) {
  const std::string parent = testing::Scratch() + "/replace";
  fs::remove_all(parent);
  const std::string dir = parent + "/out";
  fs::create_directories(dir);
  WriteFile(dir + "/run.csv", "earlier");
  WriteFile(dir + "/run2.csv", "earlier");
  WriteFile(dir + "/notes.txt", "mine");
  fs::create_directories(dir + "/sketches");
  WriteFile(dir + "/sketches/a.txt", "mine too");
  StagedDirectory staged(dir);
  WriteOutputFile(staged.path() + "/run.csv", "new");
  EXPECT_EQ(ReadFile(dir + "/run.csv"), "earlier");
  staged.Commit(IsRun);
  EXPECT_EQ(Names(dir), (std::set<std::string>{"run.csv", "notes.txt", "sketches"}));
  EXPECT_EQ(ReadFile(dir + "/run.csv"), "new");
  EXPECT_EQ(ReadFile(dir + "/notes.txt"), "mine");
  EXPECT_EQ(ReadFile(dir + "/sketches/a.txt"), "mine too");
  EXPECT_EQ(Names(parent), std::set<std::string>{"out"});
}

TEST(StagedDirectoryTest, WithoutCommitTheEarlierRunStaysAndTheStagingGoes) {
  const std::string parent = testing::Scratch() + "/abandon";
  fs::remove_all(parent);
  const std::string dir = parent + "/out";
  fs::create_directories(dir);
  WriteFile(dir + "/run.csv", "earlier");
  {
    StagedDirectory staged(dir);
    WriteOutputFile(staged.path() + "/run.csv", "new");
  }
  EXPECT_EQ(ReadFile(dir + "/run.csv"), "earlier");
  EXPECT_EQ(Names(parent), std::set<std::string>{"out"});
}

TEST(StagedDirectoryTest, AFileInTheDirectorysPlaceIsRefused) {
  const std::string path = testing::Scratch() + "/a-file";
  WriteFile(path, "x");
  try {
    StagedDirectory staged(path);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot write: Not a directory");
  }
}

}  // namespace
}  // namespace suspopt

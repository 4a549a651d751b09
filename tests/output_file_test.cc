#include "core/io/output_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "cli_test_support.h"
#include "core/common/error.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::Scratch;

std::size_t EntryCount(const std::string& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(OutputFileTest, TaggedPathPutsTheTagBeforeTheExtension) {
  EXPECT_EQ(TaggedPath("out/r.yaml", "ceres"), "out/r.ceres.yaml");
  EXPECT_EQ(TaggedPath("r", "ceres"), "r.ceres");
  EXPECT_EQ(TaggedPath("out.d/r", "lls"), "out.d/r.lls");
  EXPECT_EQ(TaggedPath("out.d/r.json", "lls"), "out.d/r.lls.json");
  EXPECT_EQ(TaggedPath(".hidden", "lls"), ".lls.hidden");
}

TEST(OutputFileTest, ReplacesTheFileWhole) {
  const std::string dir = Scratch();
  const std::string path = dir + "/out.txt";
  fs::remove(path);
  WriteOutputFile(path, "first\n");
  EXPECT_EQ(ReadFile(path), "first\n");
  fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  struct stat before {};
  stat(path.c_str(), &before);
  WriteOutputFile(path, "second\n");
  struct stat after {};
  stat(path.c_str(), &after);
  EXPECT_EQ(ReadFile(path), "second\n");
  EXPECT_NE(before.st_ino, after.st_ino);    // renamed over, not truncated in place
  EXPECT_EQ(before.st_mode, after.st_mode);  // keeps the mode of the file it replaces
  EXPECT_EQ(EntryCount(dir), 1u);            // no temporary file left
}

TEST(OutputFileTest, WritesThroughASymbolicLinkToItsTarget) {
  const std::string dir = Scratch();
  fs::remove(dir + "/link.txt");
  WriteOutputFile(dir + "/target.txt", "old");
  fs::create_symlink("target.txt", dir + "/link.txt");
  WriteOutputFile(dir + "/link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir + "/link.txt"));
  EXPECT_EQ(ReadFile(dir + "/target.txt"), "new");
}

struct FailingWrite {
  const char* label;
  std::string path;
  const char* message;
};

void PrintTo(const FailingWrite& c, std::ostream* os) { *os << c.label; }

class OutputFileErrorTest : public ::testing::TestWithParam<FailingWrite> {};

TEST_P(OutputFileErrorTest, ThrowsWithThePathAndTheSystemError) {
  try {
    WriteOutputFile(GetParam().path, "content");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), GetParam().path + ": cannot write: " + GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, OutputFileErrorTest,
    ::testing::Values(FailingWrite{"full device", "/dev/full", "No space left on device"},
                      FailingWrite{"a directory that cannot be made",
                                   "/proc/suspopt-none/dir/out.txt", "No such file or directory"},
                      FailingWrite{"a directory", "/tmp", "Is a directory"},
                      FailingWrite{"below a file", "/etc/hostname/out.txt", "Not a directory"},
                      FailingWrite{"a trailing slash", "/tmp/suspopt-none/", "Is a directory"}));

TEST(OutputFileTest, APathWithANulByteIsRefused) {
  try {
    WriteOutputFile(std::string("out\0.txt", 8), "content");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "out\\x00.txt: cannot write: the path holds a NUL byte");
  }
  EXPECT_FALSE(fs::exists("out"));
}

// A file whose mode has no write bit is refused (for root too, whom access() lets write it) and
// keeps its content.
TEST(OutputFileTest, AReadOnlyFileIsRefusedAndKept) {
  const std::string path = Scratch() + "/read-only.txt";
  fs::remove(path);
  WriteOutputFile(path, "kept");
  fs::permissions(path, fs::perms::owner_read | fs::perms::group_read);
  try {
    WriteOutputFile(path, "new");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot write: Permission denied");
  }
  EXPECT_EQ(ReadFile(path), "kept");
  fs::remove(path);
}

// A batch writes all its files or none: a failure while staging leaves the earlier files, no
// temporary and no directory it made.
TEST(OutputFileTest, ABatchWritesAllOrNothing) {
  const std::string dir = Scratch() + "/batch";
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteOutputFile(dir + "/a.txt", "earlier a");
  {
    OutputBatch batch;
    batch.Write(dir + "/a.txt", "new a");
    batch.Write(dir + "/new/b.txt", "new b");
    EXPECT_EQ(ReadFile(dir + "/a.txt"), "earlier a");  // staged, not yet in place
    EXPECT_THROW(batch.Write(dir + "/a.txt/c.txt", "c"), OutputError);
  }
  EXPECT_EQ(ReadFile(dir + "/a.txt"), "earlier a");
  EXPECT_EQ(EntryCount(dir), 1u);  // no temporary, no new/
  OutputBatch batch;
  batch.Write(dir + "/a.txt", "new a");
  batch.Write(dir + "/new/b.txt", "new b");
  batch.Commit();
  EXPECT_EQ(ReadFile(dir + "/a.txt"), "new a");
  EXPECT_EQ(ReadFile(dir + "/new/b.txt"), "new b");
  EXPECT_EQ(EntryCount(dir), 2u);
}

TEST(OutputFileTest, MakesAMissingDirectory) {
  const std::string path = Scratch() + "/new/deeper/out.txt";
  fs::remove_all(Scratch() + "/new");
  WriteOutputFile(path, "content");
  EXPECT_EQ(testing::ReadFile(path), "content");
}

TEST(OutputFileTest, WritesInPlaceWhatIsNotARegularFile) {
  EXPECT_NO_THROW(WriteOutputFile("/dev/null", "discarded"));
}

TEST(OutputFileTest, ChecksADirectoryBeforeUse) {
  const std::string dir = Scratch() + "/a/b";
  EXPECT_NO_THROW(CheckWritableDirectory(dir));
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_EQ(EntryCount(dir), 0u);
  EXPECT_THROW(CheckWritableDirectory("/dev/null/study"), OutputError);
}

}  // namespace
}  // namespace suspopt

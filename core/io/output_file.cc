#include "core/io/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const std::string& path, int error) {
  throw OutputError(path + ": cannot write: " + std::strerror(error));
}

// The process umask, read once (umask() can only be read by setting it).
mode_t Umask() {
  static const mode_t mask = [] {
    const mode_t m = umask(022);
    umask(m);
    return m;
  }();
  return mask;
}

// Writes all of `content` to `fd`; returns 0 or the errno of the failed write.
int WriteAll(int fd, std::string_view content) {
  for (std::size_t written = 0; written < content.size();) {
    const ssize_t n = write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return EIO;
    written += static_cast<std::size_t>(n);
  }
  return 0;
}

void WriteInPlace(const std::string& path, std::string_view content) {
  const int fd = open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) Fail(path, errno);
  int error = WriteAll(fd, content);
  if (close(fd) != 0 && error == 0) error = errno;
  if (error != 0) Fail(path, error);
}

// Whether the existing file may be replaced: the caller may write it, and (for root, whom
// access() lets write anything) its mode has a write bit.
bool Writable(const std::string& path, const struct stat& info) {
  if (faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0) return false;
  return (info.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) != 0;
}

// The missing directories of `dir` made (mkdir -p), deepest first, for removal if the write that
// needed them fails.
std::vector<std::string> MakeDirectories(const fs::path& dir, const std::string& path) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
    missing.push_back(d);
    if (d == d.parent_path()) break;
  }
  std::vector<std::string> made;
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) {
      const int error = errno;
      for (auto undo = made.rbegin(); undo != made.rend(); ++undo) rmdir(undo->c_str());
      Fail(path, error);
    }
    made.push_back(it->string());
  }
  return {made.rbegin(), made.rend()};
}

}  // namespace

void CheckOutputPath(const std::string& path) {
  if (path.empty()) throw OutputError("cannot write: an empty path");
  if (path.find('\0') != std::string::npos) {
    throw OutputError(Printable(path, 200) + ": cannot write: the path holds a NUL byte");
  }
  if (path.back() == '/') Fail(path, EISDIR);
  struct stat info {};
  if (stat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) Fail(path, EISDIR);
    if (S_ISREG(info.st_mode) && !Writable(path, info)) Fail(path, EACCES);
    return;
  }
  if (errno != ENOENT) Fail(path, errno);
  // The nearest existing ancestor must be a directory.
  std::error_code ec;
  for (fs::path d = fs::path(path).parent_path(); !d.empty(); d = d.parent_path()) {
    if (stat(d.c_str(), &info) == 0) {
      if (!S_ISDIR(info.st_mode)) Fail(path, ENOTDIR);
      return;
    }
    if (errno != ENOENT) Fail(path, errno);
    if (d == d.parent_path()) break;
  }
}

StagedOutput::StagedOutput(const std::string& path, std::string_view content) : path_(path) {
  CheckOutputPath(path);
  struct stat existing {};
  const bool exists = stat(path.c_str(), &existing) == 0;
  if (exists && !S_ISREG(existing.st_mode)) {
    in_place_content_ = content;
    return;
  }
  // Through a symbolic link: replace the file it points to, not the link.
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(target, ec)) {
    target = fs::weakly_canonical(target, ec);
    if (ec) Fail(path, ec.value());
  }
  target_ = target.string();
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!exists) made_directories_ = MakeDirectories(dir, path);
  try {
    int fd = -1;
    temporary_.emplace(PendingRemoval::TemporaryFile(
        (dir / ("." + target.filename().string() + ".XXXXXX")).string(), path, &fd));
    const mode_t mode = exists ? (existing.st_mode & 07777) : (0666 & ~Umask());
    int error = fchmod(fd, mode) != 0 ? errno : 0;
    if (error == 0) error = WriteAll(fd, content);
    if (error == 0 && fdatasync(fd) != 0 && errno != EINVAL) error = errno;
    if (close(fd) != 0 && error == 0) error = errno;
    if (error != 0) Fail(path, error);
  } catch (...) {
    Discard();
    throw;
  }
}

StagedOutput::StagedOutput(StagedOutput&& other) noexcept
    : path_(std::move(other.path_)),
      target_(std::move(other.target_)),
      temporary_(std::move(other.temporary_)),
      in_place_content_(std::move(other.in_place_content_)),
      made_directories_(std::move(other.made_directories_)),
      committed_(other.committed_) {
  other.temporary_.reset();
  other.made_directories_.clear();
  other.committed_ = true;
}

StagedOutput::~StagedOutput() {
  if (!committed_) Discard();
}

void StagedOutput::Discard() noexcept {
  if (temporary_) {
    unlink(temporary_->path().c_str());
    temporary_.reset();
  }
  for (const std::string& dir : made_directories_) rmdir(dir.c_str());
  made_directories_.clear();
}

void StagedOutput::Commit() {
  if (committed_) return;
  if (!temporary_) {
    committed_ = true;
    WriteInPlace(path_, in_place_content_);
    return;
  }
  if (rename(temporary_->path().c_str(), target_.c_str()) != 0) {
    const int error = errno;
    Discard();
    Fail(path_, error);
  }
  temporary_.reset();
  made_directories_.clear();
  committed_ = true;
}

void OutputBatch::Write(const std::string& path, std::string_view content) {
  staged_.emplace_back(path, content);
}

void OutputBatch::Commit() {
  for (StagedOutput& output : staged_) output.Commit();
  staged_.clear();
}

void WriteOutputFile(const std::string& path, std::string_view content) {
  StagedOutput(path, content).Commit();
}

void CheckWritableDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot write: " + ec.message());
  if (!fs::is_directory(dir, ec)) Fail(dir, ENOTDIR);
  std::string probe = (fs::path(dir) / ".suspopt-write-check.XXXXXX").string();
  const int fd = mkostemp(probe.data(), O_CLOEXEC);
  if (fd < 0) Fail(dir, errno);
  close(fd);
  unlink(probe.c_str());
}

std::string TaggedPath(const std::string& path, const std::string& tag) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return path + "." + tag;
  }
  return path.substr(0, dot) + "." + tag + path.substr(dot);
}

}  // namespace suspopt

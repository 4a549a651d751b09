#include "core/io/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/common/error.h"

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

}  // namespace

void WriteOutputFile(const std::string& path, std::string_view content) {
  if (path.empty()) throw OutputError("cannot write: an empty path");
  struct stat existing {};
  const bool exists = stat(path.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) Fail(path, EISDIR);
  if (exists && !S_ISREG(existing.st_mode)) return WriteInPlace(path, content);

  // Through a symbolic link: replace the file it points to, not the link.
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(target, ec)) {
    target = fs::canonical(target, ec);
    if (ec) Fail(path, ec.value());
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A missing directory is made, as a study's or a front's is (mkdir -p).
  if (!exists && !fs::is_directory(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec) Fail(path, ec.value());
  }
  std::string hidden = ".";
  hidden.append(target.filename().string()).append(".XXXXXX");
  std::string temporary = (dir / hidden).string();
  const int fd = mkostemp(temporary.data(), O_CLOEXEC);
  if (fd < 0) Fail(path, errno);
  const mode_t mode = exists ? (existing.st_mode & 07777) : (0666 & ~Umask());
  int error = fchmod(fd, mode) != 0 ? errno : 0;
  if (error == 0) error = WriteAll(fd, content);
  if (error == 0 && fdatasync(fd) != 0 && errno != EINVAL) error = errno;
  if (close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && rename(temporary.c_str(), target.c_str()) != 0) error = errno;
  if (error != 0) {
    unlink(temporary.c_str());
    Fail(path, error);
  }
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

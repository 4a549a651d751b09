#include "core/io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt {
namespace {

// What a path that is not a regular file names, for the one line that refuses it.
const char* KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "something other than a file";
}

}  // namespace

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  if (path.find('\0') != std::string::npos) {
    throw InputError(Printable(path, 200) + ": cannot open the " + what +
                     ": the path holds a NUL byte");
  }
  // Non-blocking, so that a named pipe without a writer cannot hold the open; checked before the
  // first read, so that no device, pipe or socket is read at all.
  const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) {
    throw InputError(path + ": cannot open the " + what + ": " + std::strerror(errno));
  }
  struct FdCloser {
    int fd;
    ~FdCloser() { close(fd); }
  } closer{fd};
  struct stat info {};
  if (fstat(fd, &info) != 0) {
    throw InputError(path + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  if (!S_ISREG(info.st_mode)) {
    throw InputError(path + ": is " + KindOf(info.st_mode) + ", not a " + what);
  }
  std::string text;
  char buffer[65536];
  while (true) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read the " + what + ": " + std::strerror(errno));
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw InputError(path + ": larger than " + std::to_string(max_bytes >> 20) +
                       " MiB, the limit for a " + what);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace suspopt

#include "core/io/internal/gnuplot.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/internal/forked_child.h"

namespace suspopt {
namespace {

// A file descriptor closed on scope exit.
struct Fd {
  int fd = -1;
  Fd() = default;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd >= 0) close(fd);
  }
};

std::string SystemError(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}

// An anonymous in-memory file holding `text`, positioned at its start.
int MemoryFile(const char* name, std::string_view text) {
  const int fd = memfd_create(name, MFD_CLOEXEC);
  if (fd < 0) return -1;
  for (std::size_t written = 0; written < text.size();) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      close(fd);
      return -1;
    }
    written += static_cast<std::size_t>(n);
  }
  lseek(fd, 0, SEEK_SET);
  return fd;
}

std::string ReadAll(int fd) {
  lseek(fd, 0, SEEK_SET);
  std::string text;
  char buffer[4096];
  ssize_t n;
  while ((n = read(fd, buffer, sizeof buffer)) > 0)
    text.append(buffer, static_cast<std::size_t>(n));
  return text;
}

}  // namespace

std::string GnuplotString(std::string_view text) {
  const std::string line = OneLine(text);
  std::string out = "'";
  for (const char c : line) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

std::string GnuplotLabel(std::string_view text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '^' || c == '_' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}' ||
        c == '\\') {
      escaped += '\\';
    }
    escaped += c;
  }
  return GnuplotString(escaped);
}

std::string RenderGnuplot(std::string_view script, double time_limit_s) {
  const Fd input(MemoryFile("gnuplot-script", script));
  const Fd messages(memfd_create("gnuplot-messages", MFD_CLOEXEC));
  if (input.fd < 0 || messages.fd < 0) throw InputError(SystemError("cannot run gnuplot"));
  int out[2];
  if (pipe2(out, O_CLOEXEC) != 0) throw InputError(SystemError("cannot run gnuplot: pipe"));
  const pid_t parent = getpid();
  FlushStandardStreams();
  const pid_t child = fork();
  if (child < 0) {
    close(out[0]);
    close(out[1]);
    throw InputError(SystemError("cannot run gnuplot: fork"));
  }
  if (child == 0) {
    // Dies with this process; gets the script on stdin, draws on stdout, talks on stderr.
    DieWithParent(parent, 127);
    if (dup2(input.fd, STDIN_FILENO) < 0 || dup2(out[1], STDOUT_FILENO) < 0 ||
        dup2(messages.fd, STDERR_FILENO) < 0) {
      _exit(127);
    }
    char program[] = "gnuplot";
    char* argv[] = {program, nullptr};
    execvp(program, argv);
    _exit(127);
  }
  close(out[1]);
  const ChildExit finished = CollectChild(child, out[0], time_limit_s);
  const int status = finished.status;
  const std::string& image = finished.output;
  if (finished.timed_out) {
    throw InputError("gnuplot did not finish within " + std::to_string(time_limit_s) + " s");
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    throw InputError("cannot run gnuplot (install gnuplot-nox)");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || image.empty()) {
    std::string text = ReadAll(messages.fd);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    throw InputError("gnuplot failed" + (text.empty() ? std::string() : ": " + OneLine(text)));
  }
  return image;
}

}  // namespace suspopt

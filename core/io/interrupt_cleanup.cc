#include "core/io/interrupt_cleanup.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <utility>

#include "core/common/error.h"

namespace suspopt {
namespace {

constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};

enum SlotState : int { kFree = 0, kClaimed = 1, kReady = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  pid_t pid = 0;
  bool directory = false;
  char path[PATH_MAX] = {};
};

// Static storage: nothing is allocated when a path is registered or when a signal removes it.
std::array<Slot, 256> slots;

// The kernel's directory entry (getdents64(2)); glibc's wrapper is not async-signal-safe.
struct KernelDirent {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

// Unlinks the entries of the directory at `path` and removes it. A few passes, because entries
// unlinked while the directory is read may move the kernel's position past others.
void RemoveDirectory(const char* path) noexcept {
  const int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buffer[4096];
    for (int pass = 0; pass < 16; ++pass) {
      bool removed = false;
      lseek(fd, 0, SEEK_SET);
      long n = 0;
      while ((n = syscall(SYS_getdents64, fd, buffer, sizeof buffer)) > 0) {
        for (long offset = 0; offset < n;) {
          const auto* entry = reinterpret_cast<const KernelDirent*>(buffer + offset);
          const char* name = entry->d_name;
          const bool dots = name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && !name[2]));
          if (!dots && unlinkat(fd, name, 0) == 0) removed = true;
          offset += entry->d_reclen;
        }
      }
      if (!removed) break;
    }
    close(fd);
  }
  rmdir(path);
}

void OnSignal(int signal_number) {
  RemovePendingPaths();
  // SA_RESETHAND restored the default action: the signal, pending until this handler returns,
  // then ends the process as it would have without the handler.
  raise(signal_number);
}

// Blocks the three signals in this thread while it lives.
class SignalsBlocked {
 public:
  SignalsBlocked() {
    sigset_t set;
    sigemptyset(&set);
    for (const int s : kSignals) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalsBlocked() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalsBlocked(const SignalsBlocked&) = delete;
  SignalsBlocked& operator=(const SignalsBlocked&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace

void InstallInterruptCleanup() {
  for (const int s : kSignals) {
    struct sigaction current {};
    sigaction(s, nullptr, &current);
    // A signal the parent ignores (nohup, a background job's SIGINT) stays ignored.
    if (current.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = OnSignal;
    sigemptyset(&action.sa_mask);
    for (const int other : kSignals) sigaddset(&action.sa_mask, other);
    action.sa_flags = SA_RESETHAND;
    sigaction(s, &action, nullptr);
  }
}

void RemovePendingPaths() noexcept {
  const int saved_errno = errno;
  const pid_t self = getpid();
  for (Slot& slot : slots) {
    if (slot.state.load(std::memory_order_acquire) != kReady || slot.pid != self) continue;
    if (slot.directory) {
      RemoveDirectory(slot.path);
    } else {
      unlink(slot.path);
    }
  }
  errno = saved_errno;
}

PendingRemoval::PendingRemoval(std::string path, bool directory) : path_(std::move(path)) {
  for (std::size_t k = 0; k < slots.size(); ++k) {
    int expected = kFree;
    if (!slots[k].state.compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) {
      continue;
    }
    Slot& slot = slots[k];
    slot.pid = getpid();
    slot.directory = directory;
    std::memcpy(slot.path, path_.c_str(), path_.size() + 1);
    slot.state.store(kReady, std::memory_order_release);
    slot_ = static_cast<int>(k);
    return;
  }
  throw OutputError(path_ + ": cannot write: more than 256 files at once");
}

PendingRemoval PendingRemoval::TemporaryFile(std::string path_template, const std::string& output,
                                             int* fd) {
  const SignalsBlocked blocked;
  *fd = mkostemp(path_template.data(), O_CLOEXEC);
  if (*fd < 0) throw OutputError(output + ": cannot write: " + std::strerror(errno));
  try {
    return PendingRemoval(path_template, false);
  } catch (...) {
    close(*fd);
    unlink(path_template.c_str());
    throw;
  }
}

PendingRemoval PendingRemoval::TemporaryDirectory(std::string path_template,
                                                  const std::string& output) {
  const SignalsBlocked blocked;
  if (mkdtemp(path_template.data()) == nullptr) {
    throw OutputError(output + ": cannot write: " + std::strerror(errno));
  }
  try {
    return PendingRemoval(path_template, true);
  } catch (...) {
    rmdir(path_template.c_str());
    throw;
  }
}

PendingRemoval::PendingRemoval(PendingRemoval&& other) noexcept
    : path_(std::move(other.path_)), slot_(other.slot_) {
  other.slot_ = -1;
}

PendingRemoval::~PendingRemoval() {
  if (slot_ >= 0)
    slots[static_cast<std::size_t>(slot_)].state.store(kFree, std::memory_order_release);
}

}  // namespace suspopt

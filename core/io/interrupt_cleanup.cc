#include "core/io/interrupt_cleanup.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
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

// Unlinks the entries of the directory at `path`; true when it removed one. Entries unlinked
// while the directory is read may move the kernel's position past others: the caller repeats.
bool EmptyDirectory(int fd) noexcept {
  alignas(8) char buffer[4096];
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
  return removed;
}

// Removes the directory at `path` and its files. Other threads may still write into it while a
// signal is handled: it is emptied again until it can be removed (a bounded number of times).
void RemoveDirectory(const char* path) noexcept {
  const int fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  for (int attempt = 0; attempt < 64; ++attempt) {
    while (EmptyDirectory(fd)) {
    }
    if (rmdir(path) == 0 || errno != ENOTEMPTY) break;
  }
  close(fd);
}

void OnSignal(int signal_number) {
  RemovePendingPaths();
  // SA_RESETHAND restored the default action and SA_NODEFER leaves the signal unblocked: it ends
  // the process here, as it would have without the handler, before another thread writes more.
  raise(signal_number);
}

// A name of six characters for a temporary file, different on every call in every thread
// (splitmix64 of a counter seeded from the clock, the process id and std::random_device).
std::string RandomSuffix() {
  static std::atomic<std::uint64_t> state{[] {
    std::random_device device;
    return (static_cast<std::uint64_t>(device()) << 32) ^ device() ^
           static_cast<std::uint64_t>(getpid()) ^
           static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  }()};
  std::uint64_t z = state.fetch_add(0x9E3779B97F4A7C15ull) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  std::string suffix(6, 'X');
  for (char& c : suffix) {
    c = kAlphabet[z % 62];
    z /= 62;
  }
  return suffix;
}

// `path_template` with its trailing XXXXXX replaced by RandomSuffix().
std::string Candidate(const std::string& path_template) {
  if (!path_template.ends_with("XXXXXX")) {
    throw std::invalid_argument("PendingRemoval: a template ends with XXXXXX");
  }
  return path_template.substr(0, path_template.size() - 6) + RandomSuffix();
}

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
    for (const int other : kSignals) {
      if (other != s) sigaddset(&action.sa_mask, other);
    }
    action.sa_flags = SA_RESETHAND | SA_NODEFER;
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
  if (path_.size() >= PATH_MAX) {
    throw OutputError(path_ + ": cannot write: " + std::strerror(ENAMETOOLONG));
  }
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

// Both register the path before they make it: a signal taken by another thread in between finds
// it registered (and removes what is not there yet, harmlessly), so nothing made stays behind.
PendingRemoval PendingRemoval::TemporaryFile(std::string path_template, const std::string& output,
                                             int* fd) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    PendingRemoval pending(Candidate(path_template), false);
    *fd = open(pending.path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (*fd >= 0) return pending;
    if (errno != EEXIST) throw OutputError(output + ": cannot write: " + std::strerror(errno));
  }
  throw OutputError(output + ": cannot write: " + std::strerror(EEXIST));
}

PendingRemoval PendingRemoval::TemporaryDirectory(std::string path_template,
                                                  const std::string& output) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    PendingRemoval pending(Candidate(path_template), true);
    if (mkdir(pending.path_.c_str(), 0700) == 0) return pending;
    if (errno != EEXIST) throw OutputError(output + ": cannot write: " + std::strerror(errno));
  }
  throw OutputError(output + ": cannot write: " + std::strerror(EEXIST));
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

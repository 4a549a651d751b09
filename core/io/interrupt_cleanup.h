// What a process must not leave behind when SIGINT, SIGTERM or SIGHUP ends it: the hidden
// temporary file of an atomic write (core/io/output_file.h) and the staging directory of a
// directory's outputs (core/io/staged_directory.h). Their paths are kept in a fixed table that a
// signal handler reads without allocating; the handler removes them and ends the process by the
// same signal, so that its exit status still says which (130 for Ctrl-C in a shell).
//
// Thread safety: registrations from several threads are safe (each takes a free slot atomically).
// A path registered by a process is removed by that process only, never by a forked child that
// inherited the table.
#pragma once

#include <string>

#include "core/common/error.h"

namespace suspopt {

// Installs the handlers of SIGINT, SIGTERM and SIGHUP that remove every registered path (a
// directory emptied again while other threads still write into it) and then end the process by
// the same signal at once. The `suspopt` command calls it first thing; a program that links the
// library and installs its own handlers (Python does) may call RemovePendingPaths from them
// instead. Idempotent.
void InstallInterruptCleanup();

// Removes every path registered now: files are unlinked, directories emptied (one level, which is
// all a staging directory holds) and removed. Async-signal-safe: only system calls.
void RemovePendingPaths() noexcept;

// A temporary file or directory to remove if a signal ends the process while this object lives
// (RAII). Its path is registered before it is made, so that a signal, whichever thread takes it,
// finds registered whatever exists.
class PendingRemoval {
 public:
  // Registers and creates a file from `path_template`, whose last six characters XXXXXX become a
  // random name (O_EXCL, mode 0600, close-on-exec, as mkostemp); *fd is its open descriptor, the
  // caller's to close.
  // Throws OutputError "OUTPUT: cannot write: <system error>" when it cannot be made (a path
  // longer than PATH_MAX cannot) or every one of the table's 256 slots is taken; nothing is left.
  static PendingRemoval TemporaryFile(std::string path_template, const std::string& output,
                                      int* fd);
  // The same for a directory (as mkdtemp, mode 0700).
  static PendingRemoval TemporaryDirectory(std::string path_template, const std::string& output);

  // The path made.
  const std::string& path() const { return path_; }

  // Unregisters without removing anything (the path was renamed into place, or removed).
  ~PendingRemoval();
  PendingRemoval(const PendingRemoval&) = delete;
  PendingRemoval& operator=(const PendingRemoval&) = delete;
  PendingRemoval(PendingRemoval&& other) noexcept;
  PendingRemoval& operator=(PendingRemoval&&) = delete;

 private:
  // Takes a slot for `path`; throws OutputError when none is free or the path is PATH_MAX long.
  PendingRemoval(std::string path, bool directory);

  std::string path_;
  int slot_ = -1;
};

}  // namespace suspopt

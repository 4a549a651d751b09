// Writing the outputs of a command: atomically, with every error reported.
//
// The promise: after WriteOutputFile returns, `path` holds exactly `content`; if it throws, or the
// process is ended by a signal while it runs, `path` holds what it held before (or does not
// exist). The content goes to a temporary file in the same directory (".NAME.XXXXXX", mode 0666
// less the umask, or the mode of the file it replaces), is flushed to the disk, closed, and
// renamed over `path`. The temporary is removed on every error and, in a process that called
// InstallInterruptCleanup (core/io/interrupt_cleanup.h), on SIGINT, SIGTERM and SIGHUP; only
// SIGKILL can leave it. Paths that are not regular files (/dev/stdout, a pipe, /dev/full) are
// written in place, with the same error checks.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/io/interrupt_cleanup.h"

namespace suspopt {

// Checks, before anything is computed or written, that `path` can be written: not empty, without
// a NUL byte, not a directory (nor a path ending in '/'), not an existing file without write
// permission (refused for root as well: a file whose mode has no write bit is not replaced), and
// under a directory or a missing one (which the write makes). Throws OutputError "PATH: cannot
// write: <reason>" ("Is a directory", "Permission denied", "Not a directory", ...).
void CheckOutputPath(const std::string& path);

// One output staged: its content in the hidden temporary beside it until Commit renames it into
// place. Destroyed uncommitted (an error, an exception elsewhere), it removes the temporary and
// the directories it made. Not thread-safe; one object per output.
class StagedOutput {
 public:
  // Checks `path` (CheckOutputPath), makes its missing directories and writes, flushes and closes
  // the temporary. A device or a pipe is kept to be written in place by Commit. Throws
  // OutputError "PATH: cannot write: <system error>"; nothing is then left.
  StagedOutput(const std::string& path, std::string_view content);
  ~StagedOutput();
  StagedOutput(StagedOutput&&) noexcept;
  StagedOutput& operator=(StagedOutput&&) = delete;
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  // Renames the temporary over the path (or writes a device in place). Throws OutputError; the
  // temporary is then removed.
  void Commit();

 private:
  void Discard() noexcept;

  std::string path_;
  std::string target_;                       // the file renamed over: a link's target
  std::optional<PendingRemoval> temporary_;  // unset for an output written in place
  std::string in_place_content_;
  std::vector<std::string> made_directories_;  // deepest first
  bool committed_ = false;
};

// Several outputs of one command as one (an axle and its right corner, a mechanism and its sweep
// table): each is staged by Write, and Commit renames them all only after every one is staged, so
// that a failure (or a signal) before Commit leaves every earlier file as it was and none of this
// run's. Not thread-safe.
class OutputBatch {
 public:
  // Stages `content` for `path` (StagedOutput: its errors).
  void Write(const std::string& path, std::string_view content);
  // Renames every staged output into place, in the order written. Throws OutputError when a
  // rename fails (a concurrent change of the directory): the outputs not yet renamed are
  // removed.
  void Commit();

 private:
  std::vector<StagedOutput> staged_;
};

// Writes one output atomically: StagedOutput(path, content).Commit(). Throws OutputError "PATH:
// cannot write: <system error>" when any step fails (a directory that cannot be made, a
// read-only one, a full disk, ...); nothing of this write is then left.
void WriteOutputFile(const std::string& path, std::string_view content);

// `path` with `tag` before its extension, for one output per solver: "out/r.yaml" + "ceres" →
// "out/r.ceres.yaml", "out/r" → "out/r.ceres"; a dot in a directory name is not an extension.
std::string TaggedPath(const std::string& path, const std::string& tag);

// Creates `dir` (and its parents) when missing and checks that a file can be created in it, so
// that a long computation does not end in an unwritable directory. Throws OutputError "DIR:
// cannot write: <system error>".
void CheckWritableDirectory(const std::string& dir);

}  // namespace suspopt

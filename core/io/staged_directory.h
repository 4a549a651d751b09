// A directory of outputs written as one run (`pareto --out DIR`): the run's files go into a hidden
// sibling, ".NAME.XXXXXX", and Commit puts it in the place of DIR in one step, so that DIR always
// holds one whole run: the earlier one until Commit, this one after. A failure or a signal
// (core/io/interrupt_cleanup.h) before Commit removes the staging directory.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/error.h"
#include "core/io/interrupt_cleanup.h"

namespace suspopt {

class StagedDirectory {
 public:
  // Makes the staging directory beside `dir` (and `dir`'s missing parents). Throws OutputError
  // "DIR: cannot write: <system error>" when `dir` exists and is not a directory, or the sibling
  // cannot be made.
  explicit StagedDirectory(const std::string& dir);
  // Removes the staging directory and what it holds unless committed.
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Where the run's files go until Commit.
  const std::string& path() const { return staging_->path(); }

  // Puts the staging directory in the place of `dir` atomically (renameat2 RENAME_EXCHANGE; a
  // plain rename when `dir` does not exist) and removes the earlier run. What the earlier `dir`
  // holds besides the earlier run (`earlier_run(name)` false: a user's notes, the input file) is
  // kept: its files are hard-linked into the staging directory before the exchange, so that no
  // signal can lose them, and its subdirectories moved back after it. Throws OutputError
  // "DIR/NAME: cannot keep: <system error>" or "DIR: cannot write: <system error>" when a link
  // or the exchange fails; DIR then holds the earlier run, untouched.
  void Commit(const std::function<bool(std::string_view name)>& earlier_run);

 private:
  std::string dir_;    // the resolved target
  std::string shown_;  // as given, for messages
  std::optional<PendingRemoval> staging_;
};

}  // namespace suspopt

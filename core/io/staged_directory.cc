#include "core/io/staged_directory.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/common/error.h"

namespace suspopt {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void FailDirectory(const std::string& path, int error) {
  throw OutputError(path + ": cannot write: " + std::strerror(error));
}

}  // namespace

StagedDirectory::StagedDirectory(const std::string& dir) : shown_(dir) {
  std::error_code ec;
  // The directory itself, not a link to it, is what is exchanged; "." and ".." are resolved.
  const fs::path target = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) FailDirectory(dir, ec.value());
  struct stat info {};
  if (stat(target.c_str(), &info) == 0 && !S_ISDIR(info.st_mode)) FailDirectory(dir, ENOTDIR);
  fs::create_directories(target.parent_path(), ec);
  if (ec) FailDirectory(dir, ec.value());
  dir_ = target.string();
  staging_.emplace(PendingRemoval::TemporaryDirectory(
      (target.parent_path() / ("." + target.filename().string() + ".XXXXXX")).string(), dir));
  // mkdtemp's 0700, widened to what mkdir would have made.
  const mode_t mask = umask(022);
  umask(mask);
  chmod(staging_->path().c_str(), 0777 & ~mask);
}

StagedDirectory::~StagedDirectory() {
  if (staging_) {
    std::error_code ec;
    fs::remove_all(staging_->path(), ec);
  }
}

void StagedDirectory::Commit(const std::function<bool(std::string_view name)>& earlier_run) {
  const std::string staging = staging_->path();
  struct stat info {};
  if (stat(dir_.c_str(), &info) != 0) {
    if (rename(staging.c_str(), dir_.c_str()) != 0) FailDirectory(shown_, errno);
    staging_.reset();
    return;
  }
  std::vector<std::string> kept_directories;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (earlier_run(name)) continue;
    if (entry.is_directory(ec) && !entry.is_symlink(ec)) {
      kept_directories.push_back(name);
    } else if (link(entry.path().c_str(), (fs::path(staging) / name).c_str()) != 0) {
      throw OutputError(shown_ + "/" + name + ": cannot keep: " + std::strerror(errno));
    }
  }
  if (ec) FailDirectory(shown_, ec.value());
  if (renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    FailDirectory(shown_, errno);
  }
  // The staging path holds the earlier run now: a signal from here on removes its files (never a
  // directory that is not empty), as this does.
  bool all_moved = true;
  for (const std::string& name : kept_directories) {
    if (rename((fs::path(staging) / name).c_str(), (fs::path(dir_) / name).c_str()) != 0) {
      all_moved = false;
    }
  }
  if (all_moved) fs::remove_all(staging, ec);
  staging_.reset();
}

}  // namespace suspopt

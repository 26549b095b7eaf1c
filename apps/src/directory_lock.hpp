#pragma once
// One writer per output directory: an advisory lock (flock) on a hidden lock file beside the directory,
// held while the run lives and released by the kernel when the process ends, however it ends.
#include <filesystem>
#include <string>

namespace acda::app {

class DirectoryLock {
 public:
  /// Takes the lock of `lock_file` (created if missing; this process's id written in it). Throws
  /// acda::InvalidArgument(option, shown_path, ...) when another process holds it, naming that process,
  /// and when the lock file cannot be made.
  DirectoryLock(const std::filesystem::path& lock_file, const std::string& option,
                const std::string& shown_path);
  /// Removes the lock file, then releases the lock.
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  std::filesystem::path path_;
  int descriptor_ = -1;
};

}  // namespace acda::app

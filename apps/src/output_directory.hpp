#pragma once
// A command's output directory, written all or nothing. Opened before the work starts, so a bad --out is
// refused at once: the directory is locked against a second acda run writing it (directory_lock.hpp), and
// the files are written into a hidden sibling staging directory. commit() moves them into place at once:
//  - a directory that is missing, or that an earlier run of the same command wrote, is replaced whole (the
//    staging directory renamed onto it: the old run's files never mix with the new run's);
//  - any other directory (one the user made, another command's, the working directory or one holding it)
//  keeps what it holds:
//    only this run's files are moved into it, each whole, after all of them are written.
// Left without commit() (an exception, or SIGINT / SIGTERM / SIGHUP through interrupt_cleanup.hpp), it
// removes the staging directory, the lock and every directory it made, and leaves an older run untouched.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "directory_lock.hpp"
#include "interrupt_cleanup.hpp"

namespace acda::app {

struct OutputFile {
  std::string name;  ///< path inside the output directory (e.g. "table1.csv", "figures/fig4.png")
  std::string content;
};

class OutputDirectory {
 public:
  /// `path` as the user gave it (messages show it so); `option` the command-line option that chose it
  /// (e.g. "--out"), named in every error; `command` the command writing it (e.g. "reproduce"). Throws
  /// acda::InvalidArgument naming `option` and `path` when it is a file, lies under a file, is not writable
  /// or is being written by another acda run.
  OutputDirectory(std::filesystem::path path, std::string option, std::string command);
  ~OutputDirectory();  ///< without commit(): undoes everything, as described above
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// The directory as the user named it, for messages: where the files are after commit().
  const std::filesystem::path& path() const { return path_; }
  /// Where the command writes (files it streams, scripts it runs); becomes path() on commit().
  const std::filesystem::path& staging() const { return staging_; }

  /// Writes each file into the staging directory (subdirectories made), every write and close checked.
  /// Throws acda::InvalidArgument naming the option and the file when a write fails (a full disk).
  void write(const std::vector<OutputFile>& files) const;

  /// Moves the run's files into place (see above). Throws acda::InvalidArgument when a rename fails.
  void commit();

 private:
  void abandon() noexcept;  ///< removes the staging directory and what the constructor made
  void replace_whole();
  void move_each_into_place();

  std::filesystem::path path_;
  std::filesystem::path target_;  ///< path_ made absolute and normal
  std::filesystem::path staging_;
  std::string option_;
  std::string command_;
  std::vector<std::filesystem::path> made_parents_;  ///< created for this run, innermost first
  std::unique_ptr<DirectoryLock> lock_;
  bool committed_ = false;
  std::optional<InterruptCleanup> on_interrupt_;
};

/// The help of every command's --out.
inline constexpr const char* kOutputDirectoryHelp =
    "Output directory (created if missing), written all or nothing: an earlier run of the same command "
    "there is replaced whole, any other directory keeps its other files";

/// The command's output directory on the process that writes (rank 0 of an MPI run); nothing on the others.
std::optional<OutputDirectory> open_output_directory(const std::filesystem::path& path,
                                                     const std::string& command);

}  // namespace acda::app

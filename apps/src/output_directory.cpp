#include "output_directory.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "acda/error.hpp"
#include "processes.hpp"

namespace acda::app {
namespace fs = std::filesystem;
namespace {

// Marks a directory as one run of one command's output: what "an earlier run of the same command wrote".
constexpr const char* kMarkerName = ".acda-output";

std::string marker_text(const std::string& command) {
  return "acda " + command + "\n";
}

std::string read_marker(const fs::path& directory) {
  std::ifstream file(directory / kMarkerName, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

std::runtime_error rename_failure(const fs::path& from, const fs::path& to) {
  return std::runtime_error("cannot move " + from.string() + " to " + to.string() + ": " +
                            std::strerror(errno));
}

// Swaps what `a` and `b` name (files or directories): atomically where the file system can, else by three
// renames through `aside` (then `b` is missing for a moment).
void exchange(const fs::path& a, const fs::path& b, const fs::path& aside) {
  if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0)
    return;
  if (errno != EINVAL && errno != ENOSYS)
    throw rename_failure(a, b);
  if (::rename(b.c_str(), aside.c_str()) != 0)
    throw rename_failure(b, aside);
  if (::rename(a.c_str(), b.c_str()) != 0)
    throw rename_failure(a, b);
  if (::rename(aside.c_str(), a.c_str()) != 0)
    throw rename_failure(aside, a);
}

// Writes `content` to `path`, the write and the close checked; `shown` names the file in the message.
void write_checked(const fs::path& path, const std::string& content, const fs::path& shown) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  out.close();
  if (!out)
    throw std::runtime_error("cannot write " + shown.string() + ": " + std::strerror(errno));
}

// Whether the working directory is `directory` or lies inside it: replacing it would pull the directory
// out from under the process (and the user's shell).
bool holds_working_directory(const fs::path& directory) {
  std::error_code error;
  const fs::path inside = fs::weakly_canonical(fs::current_path(), error);
  const fs::path outer = fs::weakly_canonical(directory, error);
  return !error &&
         std::mismatch(outer.begin(), outer.end(), inside.begin(), inside.end()).first == outer.end();
}

void remove_tree(const fs::path& path) noexcept {
  std::error_code ignored;
  for (int attempt = 0; attempt < 3 && fs::exists(fs::symlink_status(path, ignored)); ++attempt)
    fs::remove_all(path, ignored);  // again if a file appeared in it meanwhile (a plotting child process)
}

}  // namespace

OutputDirectory::OutputDirectory(fs::path path, std::string option, std::string command)
    : path_(std::move(path)), option_(std::move(option)), command_(std::move(command)) {
  const auto refused = [&](const std::string& reason) {
    return InvalidArgument(option_, path_.string(), reason);
  };
  if (path_.empty())
    throw refused("must name a directory");
  target_ = fs::absolute(path_).lexically_normal();
  if (!target_.has_filename())
    target_ = target_.parent_path();
  if (!target_.has_filename())
    throw refused("must not be the root directory");
  std::error_code error;
  if (const fs::file_status status = fs::status(target_, error);
      fs::exists(status) && !fs::is_directory(status))
    throw refused("must be a directory: it is a file");
  try {
    const fs::path parent = target_.parent_path();
    std::vector<fs::path> missing;  // innermost first
    for (fs::path p = parent; !fs::exists(p, error); p = p.parent_path())
      missing.push_back(p);
    for (auto p = missing.rbegin(); p != missing.rend(); ++p) {
      if (!fs::create_directory(*p, error) && error)
        throw refused("must be a writable directory (cannot make " + p->string() + ": " + error.message() +
                      ")");
      made_parents_.insert(made_parents_.begin(), *p);
    }
    if (!fs::is_directory(parent, error))
      throw refused("must be a writable directory (" + parent.string() + " is a file)");
    if (fs::exists(target_) && ::access(target_.c_str(), W_OK | X_OK) != 0)
      throw refused("must be a writable directory (" + std::string(std::strerror(errno)) + ")");
    const std::string name = target_.filename().string();
    lock_ = std::make_unique<DirectoryLock>(parent / ("." + name + ".lock"), option_, path_.string());
    on_interrupt_.emplace([this] { abandon(); });
    // Staging directories of runs that were killed outright (SIGKILL, power): no one else can hold them now.
    const std::string staging_prefix = "." + name + ".acda-";
    for (const fs::directory_entry& entry : fs::directory_iterator(parent, error))
      if (entry.path().filename().string().rfind(staging_prefix, 0) == 0)
        remove_tree(entry.path());
    staging_ = parent / (staging_prefix + std::to_string(::getpid()));
    if (!fs::create_directory(staging_, error))
      throw refused("must be a writable directory (cannot make " + staging_.string() + ": " +
                    error.message() + ")");
  } catch (...) {
    on_interrupt_.reset();
    abandon();
    throw;
  }
}

OutputDirectory::~OutputDirectory() {
  on_interrupt_.reset();
  if (!committed_)
    abandon();
}

void OutputDirectory::abandon() noexcept {
  if (committed_)
    return;
  if (!staging_.empty())
    remove_tree(staging_);
  lock_.reset();
  std::error_code ignored;
  for (const fs::path& parent : made_parents_)
    fs::remove(parent, ignored);  // only while empty: never what another process put there meanwhile
}

void OutputDirectory::write(const std::vector<OutputFile>& files) const {
  const std::lock_guard<std::mutex> lock(interrupt_mutex());
  for (const OutputFile& file : files) {
    const fs::path path = staging_ / file.name;
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error)
      throw std::runtime_error("cannot write " + (path_ / file.name).string() + ": " + error.message());
    write_checked(path, file.content, path_ / file.name);
  }
}

void OutputDirectory::commit() {
  const std::lock_guard<std::mutex> lock(interrupt_mutex());
  write_checked(staging_ / kMarkerName, marker_text(command_), path_ / kMarkerName);
  std::error_code error;
  if (!fs::exists(target_, error)) {
    if (::rename(staging_.c_str(), target_.c_str()) != 0)
      throw rename_failure(staging_, target_);
  } else if (read_marker(target_) == marker_text(command_) && !holds_working_directory(target_)) {
    replace_whole();
  } else {
    move_each_into_place();
  }
  committed_ = true;
  remove_tree(staging_);  // the older run's files, swapped out
  lock_.reset();
}

void OutputDirectory::replace_whole() {
  exchange(staging_, target_, staging_.string() + ".aside");
}

void OutputDirectory::move_each_into_place() {
  std::error_code error;
  fs::remove(staging_ / kMarkerName, error);
  if (const std::string marker = read_marker(target_); !marker.empty() && marker != marker_text(command_))
    fs::remove(target_ / kMarkerName, error);  // now more than one command's: replaced whole by neither
  std::vector<fs::path> entries;
  for (const fs::directory_entry& entry : fs::directory_iterator(staging_))
    entries.push_back(entry.path());
  for (const fs::path& entry : entries) {
    const fs::path destination = target_ / entry.filename();
    if (fs::exists(fs::symlink_status(destination, error)))
      exchange(entry, destination, staging_.string() + ".aside");
    else if (::rename(entry.c_str(), destination.c_str()) != 0)
      throw rename_failure(entry, destination);
  }
}

std::optional<OutputDirectory> open_output_directory(const fs::path& path, const std::string& command) {
  if (!is_root_process())
    return std::nullopt;
  return std::optional<OutputDirectory>(std::in_place, path, "--out", command);
}

}  // namespace acda::app

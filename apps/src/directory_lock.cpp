#include "directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "acda/error.hpp"

namespace acda::app {
namespace {

std::string holder_of(int descriptor) {
  char text[32] = {};
  const ssize_t size = ::pread(descriptor, text, sizeof text - 1, 0);
  return size > 0 ? std::string(text, static_cast<std::size_t>(size)) : std::string("unknown");
}

// The file at `path` is still the one `descriptor` opened (its last holder removes it before releasing).
bool is_same_file(int descriptor, const std::filesystem::path& path) {
  struct stat opened {};
  struct stat named {};
  return ::fstat(descriptor, &opened) == 0 && ::stat(path.c_str(), &named) == 0 &&
         opened.st_dev == named.st_dev && opened.st_ino == named.st_ino;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::filesystem::path& lock_file, const std::string& option,
                             const std::string& shown_path)
    : path_(lock_file) {
  for (;;) {
    descriptor_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (descriptor_ < 0)
      throw InvalidArgument(
          option, shown_path,
          "must be a writable directory (cannot make " + path_.string() + ": " + std::strerror(errno) + ")");
    if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
      const std::string holder = holder_of(descriptor_);
      ::close(descriptor_);
      throw InvalidArgument(option, shown_path,
                            "is being written by another acda run (process " + holder +
                                "): wait for it to end, or choose another directory");
    }
    if (is_same_file(descriptor_, path_))
      break;
    ::close(descriptor_);  // taken from a holder that removed it meanwhile: try the new file
  }
  const std::string pid = std::to_string(::getpid());
  // The process id is for a second writer's message only: the lock holds without it.
  if (::ftruncate(descriptor_, 0) == 0) {
    [[maybe_unused]] const ssize_t written = ::pwrite(descriptor_, pid.data(), pid.size(), 0);
  }
}

DirectoryLock::~DirectoryLock() {
  ::unlink(path_.c_str());
  ::close(descriptor_);
}

}  // namespace acda::app

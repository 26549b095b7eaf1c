#pragma once
// Runs the built `acda` binary (ACDA_EXECUTABLE) in a fresh temporary directory, for end-to-end tests.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace acda::test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

struct AcdaResult {
  int exit_status = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// A temporary directory, removed at the end of the test: `work()` is the working directory of the runs,
/// empty but for what a test or acda puts there; the captured stdout and stderr live beside it.
class AcdaSandbox {
 public:
  AcdaSandbox() {
    static std::atomic<int> counter{0};
    root_ = std::filesystem::temp_directory_path() /
            ("acda_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "work");
  }
  ~AcdaSandbox() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  AcdaSandbox(const AcdaSandbox&) = delete;
  AcdaSandbox& operator=(const AcdaSandbox&) = delete;

  std::filesystem::path work() const { return root_ / "work"; }

  /// Runs `acda <arguments>` (shell words; paths relative to work()).
  AcdaResult run(const std::string& arguments) const { return run_under("", arguments); }

  /// Runs `<launcher> acda <arguments>`, e.g. launcher "mpirun -np 2".
  AcdaResult run_under(const std::string& launcher, const std::string& arguments) const {
    return run_to(launcher, arguments, (root_ / "stdout").string());
  }

  /// Runs `<launcher> acda <arguments>` with its standard output sent to `stdout_path` (e.g. /dev/full);
  /// `out` of the result is then empty.
  AcdaResult run_to(const std::string& launcher, const std::string& arguments,
                    const std::string& stdout_path) const {
    std::filesystem::remove(root_ / "stdout");
    const int status = std::system(shell_line(launcher, arguments, stdout_path).c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(root_ / "stdout"),
            read_text(root_ / "stderr")};
  }

  /// Starts `acda <arguments>` in the background (its own process, not a shell's child) and returns its
  /// process id, for a test that signals it; wait for it with finish().
  pid_t start(const std::string& arguments) const {
    const std::string line = "exec '" + std::string(ACDA_EXECUTABLE) + "' " + arguments + " > '" +
                             (root_ / "stdout").string() + "' 2> '" + (root_ / "stderr").string() + "'";
    const pid_t child = ::fork();
    if (child == 0) {
      if (::chdir(work().c_str()) == 0)
        ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    return child;
  }

  /// Waits for a process of start() to end: its raw wait status (WIFSIGNALED, WTERMSIG, ...).
  static int finish(pid_t child) {
    int status = 0;
    while (::waitpid(child, &status, 0) < 0)
      if (errno != EINTR)
        return -1;
    return status;
  }

  std::string captured_stderr() const { return read_text(root_ / "stderr"); }

 private:
  std::string shell_line(const std::string& launcher, const std::string& arguments,
                         const std::string& stdout_path) const {
    return "cd '" + work().string() + "' && " + launcher + " '" + ACDA_EXECUTABLE + "' " + arguments +
           " > '" + stdout_path + "' 2> '" + (root_ / "stderr").string() + "'";
  }
  std::filesystem::path root_;
};

}  // namespace acda::test

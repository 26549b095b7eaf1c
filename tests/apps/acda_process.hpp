#pragma once
// Runs the built `acda` binary (ACDA_EXECUTABLE) in a fresh temporary directory, for end-to-end tests.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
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
    const std::string command = "cd '" + work().string() + "' && " + launcher + " '" + ACDA_EXECUTABLE +
                                "' " + arguments + " > '" + (root_ / "stdout").string() + "' 2> '" +
                                (root_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(root_ / "stdout"),
            read_text(root_ / "stderr")};
  }

 private:
  std::filesystem::path root_;
};

}  // namespace acda::test

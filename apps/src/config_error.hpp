#pragma once
// Bad input in a config file: an acda::InvalidArgument (so main() prints it and exits 2) that also names
// the file and, where known, the line: "run.toml:12: uav2.mobility.speed_min_mps = -1: must be >= 0".
#include <optional>
#include <string>

#include "acda/error.hpp"

namespace acda::app {

class ConfigFileError : public InvalidArgument {
 public:
  /// `cause`: the key, its value and what is allowed; `line`: 1-based, where the key stands in the file.
  ConfigFileError(std::string file, std::optional<int> line, const InvalidArgument& cause)
      : InvalidArgument(cause),
        file_(std::move(file)),
        line_(line),
        message_(location() + ": " + cause.what()) {}

  /// A TOML syntax error at `line`, which reads `text`; `description` is the parser's.
  static ConfigFileError syntax(std::string file, int line, const std::string& text,
                                const std::string& description) {
    ConfigFileError error(std::move(file), line, InvalidArgument("TOML syntax", text, description));
    error.message_ = error.location() + ": TOML syntax error: " + description + ", in `" + text + "`";
    return error;
  }

  const char* what() const noexcept override { return message_.c_str(); }
  const std::string& file() const { return file_; }
  std::optional<int> line() const { return line_; }
  /// "file:line", or "file" when the line is not known.
  std::string location() const { return file_ + (line_ ? ":" + std::to_string(*line_) : std::string()); }

 private:
  std::string file_;
  std::optional<int> line_;
  std::string message_;
};

}  // namespace acda::app

#pragma once
// Writing a command's output files all or nothing: each goes to a temporary file in the output directory,
// then all are renamed into place, so a failure never leaves a half-written file behind.
#include <filesystem>
#include <string>
#include <vector>

namespace acda::app {

struct OutputFile {
  std::string name;  ///< file name inside the output directory.
  std::string content;
};

/// Writes `files` into `directory` (created if missing). Throws acda::InvalidArgument naming `option` (the
/// command's option that chose the directory, e.g. "--out") when the directory cannot be created or written.
void write_output_files(const std::filesystem::path& directory, const std::string& option,
                        const std::vector<OutputFile>& files);

}  // namespace acda::app

#include "output_files.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "acda/error.hpp"

namespace acda::app {
namespace {

// A name no other file of the directory has: hidden, and unique to this process.
std::filesystem::path temporary_path(const std::filesystem::path& directory, const std::string& name) {
  return directory / ("." + name + ".tmp" + std::to_string(::getpid()));
}

void remove_all(const std::vector<std::filesystem::path>& paths) {
  std::error_code ignored;
  for (const auto& path : paths)
    std::filesystem::remove(path, ignored);
}

}  // namespace

void write_output_files(const std::filesystem::path& directory, const std::string& option,
                        const std::vector<OutputFile>& files) {
  const auto unwritable = [&](const std::string& reason) {
    return InvalidArgument(option, directory.string(), "must be a writable directory (" + reason + ")");
  };
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error)
    throw unwritable(error.message());
  if (!std::filesystem::is_directory(directory))
    throw unwritable("it is not a directory");

  std::vector<std::filesystem::path> temporaries;
  for (const OutputFile& file : files) {
    temporaries.push_back(temporary_path(directory, file.name));
    std::ofstream out(temporaries.back(), std::ios::binary | std::ios::trunc);
    out << file.content;
    out.close();
    if (!out) {
      remove_all(temporaries);
      throw unwritable("cannot write " + temporaries.back().string());
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::filesystem::rename(temporaries[i], directory / files[i].name, error);
    if (error) {
      remove_all(temporaries);
      throw unwritable("cannot rename into " + (directory / files[i].name).string() + ": " + error.message());
    }
  }
}

}  // namespace acda::app

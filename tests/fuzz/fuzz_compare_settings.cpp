// libFuzzer target of the settings file of `acda uq compare --config FILE` (apps/src/uq_comparison.*: TOML
// text -> CompareSettings, then its two distribution specs -> uq::parse_distribution, as run_compare reads
// them). Whatever the text, the result is settings or an acda::InvalidArgument; a crash, a sanitizer report
// or another exception is a finding. The loader takes a path, so each input goes through a file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "uq_comparison.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("acda_fuzz_compare_" + std::to_string(getpid()) + ".toml"))
          .string();
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const acda::studies::BackendComparisonSpec settings = acda::app::load_compare_settings(path);
    (void)acda::uq::parse_distribution("speed", settings.speed);
    (void)acda::uq::parse_distribution("curvature", settings.curvature);
  } catch (const acda::InvalidArgument&) {
    // bad input, rejected as it must be
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz_compare_settings: threw something other than acda::InvalidArgument: %s\n",
                 error.what());
    std::abort();
  }
  return 0;
}

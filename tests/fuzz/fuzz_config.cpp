// libFuzzer target of the config loader (apps/src/config_file.*): TOML text -> Config. Whatever the text, the
// loader returns a Config or throws acda::InvalidArgument (a ConfigFileError naming file, line, key, value);
// anything else -- a crash, a sanitizer report, another exception -- is a finding. A text it accepts must
// also print (format_config) to a file that loads back and prints the same, as `acda config` promises.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "acda/error.hpp"
#include "acda/solvers/register.hpp"
#include "config_file.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_config: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  acda::solvers::register_solvers();  // as the acda executable does: the config names its solvers
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  acda::app::Config config;
  try {
    config = acda::app::parse_config(text, "fuzz.toml");
  } catch (const acda::InvalidArgument&) {
    return 0;  // bad input, rejected as it must be
  } catch (const std::exception& error) {
    finding("parse_config threw something other than acda::InvalidArgument:", error.what());
  }
  const std::string printed = acda::app::format_config(config);
  try {
    if (acda::app::format_config(acda::app::parse_config(printed, "printed.toml")) != printed)
      finding("the printed config loads back to other values:", printed);
  } catch (const std::exception& error) {
    finding("the printed config of an accepted file does not load back:",
            std::string(error.what()) + "\n" + printed);
  }
  return 0;
}

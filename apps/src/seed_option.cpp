#include "seed_option.hpp"

#include <charconv>
#include <limits>
#include <system_error>

namespace acda::app {
namespace {

/// "" when `text` is all decimal digits and fits 64 unsigned bits; else what is wrong (CLI11 prefixes
/// "--seed: ").
std::string seed_problem(const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || text.front() == '+' || error != std::errc() || stop != end)
    return text + " is not a decimal integer in [0, " +
           std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]";
  return {};
}

}  // namespace

CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& description) {
  return command.add_option("--seed", seed, description)
      ->check(CLI::Validator([](std::string& text) { return seed_problem(text); }, "UINT64"))
      ->capture_default_str();
}

}  // namespace acda::app

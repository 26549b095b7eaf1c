#pragma once
// The --seed option of every command: a decimal integer in [0, 2^64 - 1], refused otherwise before anything
// runs (a sign, a fraction, an exponent, a base prefix, or a value past 2^64 - 1 that would wrap or
// saturate).
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace acda::app {

/// Adds --seed, bound to `seed`, with `description` and the default shown.
CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed, const std::string& description);

}  // namespace acda::app

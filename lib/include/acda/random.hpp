#pragma once
// Explicit randomness: every random draw in acda comes from a generator the caller seeds.
// Independent streams for independent purposes are derived from (seed, stream id), so that a result
// depends on the seed alone, never on thread count or evaluation order.
#include <cstdint>
#include <random>

namespace acda {

using Rng = std::mt19937_64;

/// A generator for one purpose (`stream`) of one realisation (`seed`). Different (seed, stream) pairs give
/// statistically independent generators (std::seed_seq mixes both words into the whole state).
inline Rng make_stream(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32)};
  return Rng(sequence);
}

}  // namespace acda

#pragma once
// Explicit randomness: every random draw in acda comes from a generator the caller seeds.
// Independent streams for independent purposes are derived from (seed, stream id), so that a result
// depends on the seed alone, never on thread count or evaluation order.
//
// The engine is PCG64 (O'Neill 2014, Debian's libpcg-cpp-dev): 32 bytes of state, cheap to construct for each
// realisation and stream (unlike a Mersenne Twister's 2.5 KB), with 2^127 selectable streams.
// Inside acda, draws use Boost.Random's distributions (ziggurat normal) or uq::BlockDraws (blocks of draws):
// both give the same numbers on every standard library, unlike std::normal_distribution.
#include <cstdint>

#include <pcg_random.hpp>

namespace acda {

/// acda's random engine: PCG64.
using Rng = pcg64;

/// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijective mix of 64 bits with full avalanche.
inline std::uint64_t mix_bits(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// The generator for one purpose (`stream`) of one realisation (`seed`): PCG's own stream selector keeps
/// the streams of one seed distinct sequences; the seed is mixed so nearby seeds start far apart.
inline Rng make_stream(std::uint64_t seed, std::uint64_t stream) {
  return Rng(mix_bits(seed), stream);
}

}  // namespace acda

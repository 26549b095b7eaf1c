#pragma once
// Uniform and standard normal draws in blocks, for a caller that needs many at once (a particle cloud's
// switches and roughening). One PCG64 step is a serial 128-bit multiply, so a loop over one engine waits on
// it; BlockDraws keeps two engines, streams (seed, first_stream + k) of random.hpp, and draws element j of
// a block from engine j mod 2, so that their steps overlap (a draw that needs more than one step
// takes the rest from its own engine after the block's first steps). A block's values depend on the seed, the
// streams and the order of the calls alone.
//
// The normals come from the ziggurat of Marsaglia and Tsang (2000) in Doornik's form (2005): 256 layers,
// the layer index from the low 8 bits of a 64-bit draw and the uniform from its top 53 bits (independent
// bits), the exact tail beyond r = 3.6541528853610088 by Marsaglia's method; exact in distribution up to
// the uniform's 53-bit resolution.
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "acda/random.hpp"

namespace acda::uq {

/// Two interleaved PCG64 streams that fill arrays with U[0, 1) and N(0, 1) draws.
class BlockDraws {
 public:
  /// The engines make_stream(seed, first_stream) and make_stream(seed, first_stream + 1).
  BlockDraws(std::uint64_t seed, std::uint64_t first_stream);

  /// out[j] ~ U[0, 1) with 53 random bits, j < count (count >= 0).
  void fill_uniform(double* out, std::ptrdiff_t count);
  /// out[j] ~ N(0, 1), j < count (count >= 0).
  void fill_standard_normal(double* out, std::ptrdiff_t count);

 private:
  std::array<Rng, 2> engines_;
  std::vector<std::pair<std::ptrdiff_t, std::uint64_t>> outside_;  // scratch: draws outside their rectangle
};

}  // namespace acda::uq

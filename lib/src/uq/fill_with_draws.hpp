#pragma once
// The loop of every Distribution::sample: out[j] = draw(engine) for each j, on a local copy of the caller's
// engine, written back at the end. With the engine behind a reference, GCC 12 reloads and stores its 128-bit
// state around every store to `out` (callgrind: 19 % more instructions for Uniform, 7 % for Normal).
#include "acda/uq/distribution.hpp"

namespace acda::uq::detail {

template <class Draw>
void fill_with_draws(Rng& rng, InputRow out, Draw&& draw) {
  Rng local = rng;
  for (Eigen::Index j = 0; j < out.size(); ++j)
    out[j] = draw(local);
  rng = local;
}

}  // namespace acda::uq::detail

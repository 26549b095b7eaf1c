#include "acda/uq/distribution.hpp"
#include "fill_with_draws.hpp"

namespace acda::uq {

void Distribution::sample(Rng& rng, InputRow out) const {
  detail::fill_with_draws(rng, out, [&](Rng& engine) { return quantile(open_unit_uniform(engine)); });
}

}  // namespace acda::uq

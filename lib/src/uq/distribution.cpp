#include "acda/uq/distribution.hpp"

namespace acda::uq {

void Distribution::sample(Rng& rng, InputRow out) const {
  for (Eigen::Index j = 0; j < out.size(); ++j)
    out[j] = quantile(open_unit_uniform(rng));
}

}  // namespace acda::uq

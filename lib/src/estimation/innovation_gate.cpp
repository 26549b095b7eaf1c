#include "acda/estimation/innovation_gate.hpp"

#include <boost/math/special_functions/gamma.hpp>

#include "acda/require.hpp"

namespace acda::estimation {

void GateOptions::validate(const std::string& prefix) const {
  if (!(probability >= 0.0 && probability < 0.5))
    throw InvalidArgument(prefix + "probability", to_text(probability), "must be in [0, 0.5)");
  if (recovery_after < 1 || recovery_after > 1000)
    throw InvalidArgument(prefix + "recovery_after", std::to_string(recovery_after), "must be in [1, 1000]");
  if (!(noise_margin >= 0.0 && noise_margin <= 100.0))
    throw InvalidArgument(prefix + "noise_margin", to_text(noise_margin), "must be in [0, 100]");
  if (!(rssi_noise_margin >= 0.0 && rssi_noise_margin <= 100.0))
    throw InvalidArgument(prefix + "rssi_noise_margin", to_text(rssi_noise_margin), "must be in [0, 100]");
}

InnovationGate::InnovationGate(const GateOptions& options)
    : enabled_(options.probability > 0.0),
      recovery_after_(options.recovery_after),
      margins_{options.noise_margin, options.rssi_noise_margin} {
  thresholds_.fill(std::numeric_limits<double>::infinity());
  if (!enabled_)
    return;
  // The chi-square(k) upper quantile: P(X > x) = Q(k/2, x/2) = probability.
  for (int dimension = 1; dimension <= kMaxGateDimension; ++dimension)
    thresholds_[static_cast<std::size_t>(dimension)] =
        2.0 * boost::math::gamma_q_inv(0.5 * dimension, options.probability);
}

}  // namespace acda::estimation

#include <algorithm>
#include <cmath>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "fill_with_draws.hpp"
#include "representable_scale.hpp"

namespace acda::uq {

Uniform::Uniform(double lower, double upper) : lower_(lower), upper_(upper) {
  require_finite("uniform.lower", lower);
  require_finite("uniform.upper", upper);
  if (!(lower < upper))
    throw InvalidArgument("uniform.upper", to_text(upper), "must be > lower = " + to_text(lower));
  detail::require_representable_location("uniform.lower", lower);
  detail::require_representable_location("uniform.upper", upper);
  detail::require_representable_scale("uniform.[lower, upper]", detail::interval_text(lower, upper),
                                      "the width", upper - lower, std::max(std::abs(lower), std::abs(upper)));
}

std::string Uniform::describe() const {
  return "uniform:" + to_text(lower_) + "," + to_text(upper_);
}

double Uniform::variance() const {
  return (upper_ - lower_) * (upper_ - lower_) / 12.0;
}

double Uniform::pdf(double x) const {
  return (x >= lower_ && x <= upper_) ? 1.0 / (upper_ - lower_) : 0.0;
}

double Uniform::quantile(double probability) const {
  return lower_ + probability * (upper_ - lower_);
}

void Uniform::sample(Rng& rng, InputRow out) const {
  const double width = upper_ - lower_;
  detail::fill_with_draws(rng, out, [&](Rng& engine) { return lower_ + width * open_unit_uniform(engine); });
}

RecurrenceCoefficients Uniform::recurrence(int count) const {
  return affine_image(legendre_recurrence(count), 0.5 * (lower_ + upper_), 0.5 * (upper_ - lower_));
}

}  // namespace acda::uq

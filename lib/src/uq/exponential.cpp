#include <cmath>

#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "fill_with_draws.hpp"
#include "representable_scale.hpp"

namespace acda::uq {

Exponential::Exponential(double rate) : rate_(rate) {
  require_positive("exponential.rate", rate);
  detail::require_representable_scale("exponential.rate", to_text(rate), "1 / rate", 1.0 / rate, 0.0);
}

std::string Exponential::describe() const {
  return "exponential:" + to_text(rate_);
}

Support Exponential::support() const {
  return {0.0, std::numeric_limits<double>::infinity()};
}

double Exponential::pdf(double x) const {
  return x < 0.0 ? 0.0 : rate_ * std::exp(-rate_ * x);
}

double Exponential::quantile(double probability) const {
  return -std::log1p(-probability) / rate_;
}

void Exponential::sample(Rng& rng, InputRow out) const {
  detail::fill_with_draws(rng, out,
                          [&](Rng& engine) { return -std::log(open_unit_uniform(engine)) / rate_; });
}

RecurrenceCoefficients Exponential::recurrence(int count) const {
  return affine_image(laguerre_recurrence(count), 0.0, 1.0 / rate_);
}

}  // namespace acda::uq

#include <algorithm>
#include <cmath>
#include <random>

#include <boost/math/special_functions/beta.hpp>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "fill_with_draws.hpp"
#include "representable_scale.hpp"

namespace acda::uq {

Beta::Beta(double a, double b, double lower, double upper) : a_(a), b_(b), lower_(lower), upper_(upper) {
  require_positive("beta.a", a);
  require_positive("beta.b", b);
  require_finite("beta.lower", lower);
  require_finite("beta.upper", upper);
  if (!(lower < upper))
    throw InvalidArgument("beta.upper", to_text(upper), "must be > lower = " + to_text(lower));
  // Shapes whose Jacobi recurrence (a - 1, b - 1 > -1) and Gauss rule double precision still resolves.
  for (const auto& [field, shape] : {std::pair{"beta.a", a}, std::pair{"beta.b", b}})
    if (!(shape >= 1e-6 && shape <= 1e12))
      throw InvalidArgument(field, to_text(shape), "must be in [1e-6, 1e12]");
  detail::require_representable_location("beta.lower", lower);
  detail::require_representable_location("beta.upper", upper);
  detail::require_representable_scale("beta.[lower, upper]", detail::interval_text(lower, upper), "the width",
                                      upper - lower, std::max(std::abs(lower), std::abs(upper)));
  log_normaliser_ = std::lgamma(a) + std::lgamma(b) - std::lgamma(a + b) + std::log(upper - lower);
}

std::string Beta::describe() const {
  std::string text = "beta:" + to_text(a_) + "," + to_text(b_);
  if (lower_ != 0.0 || upper_ != 1.0)
    text += "," + to_text(lower_) + "," + to_text(upper_);
  return text;
}

double Beta::mean() const {
  return lower_ + (upper_ - lower_) * a_ / (a_ + b_);
}

double Beta::variance() const {
  const double s = a_ + b_;
  return (upper_ - lower_) * (upper_ - lower_) * a_ * b_ / (s * s * (s + 1.0));
}

double Beta::pdf(double x) const {
  const double t = (x - lower_) / (upper_ - lower_);
  if (t < 0.0 || t > 1.0)
    return 0.0;
  return std::exp((a_ - 1.0) * std::log(t) + (b_ - 1.0) * std::log1p(-t) - log_normaliser_);
}

double Beta::quantile(double probability) const {
  return lower_ + (upper_ - lower_) * boost::math::ibeta_inv(a_, b_, probability);
}

void Beta::sample(Rng& rng, InputRow out) const {
  std::gamma_distribution<double> first(a_, 1.0), second(b_, 1.0);
  detail::fill_with_draws(rng, out, [&](Rng& engine) {
    const double g = first(engine);
    return lower_ + (upper_ - lower_) * g / (g + second(engine));
  });
}

RecurrenceCoefficients Beta::recurrence(int count) const {
  // t = (1 + y) / 2 with y ~ Jacobi weight (1 - y)^(b-1) (1 + y)^(a-1) on [-1, 1].
  return affine_image(jacobi_recurrence(count, b_ - 1.0, a_ - 1.0), 0.5 * (lower_ + upper_),
                      0.5 * (upper_ - lower_));
}

}  // namespace acda::uq

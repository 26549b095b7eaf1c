#include <cmath>

#include <boost/random/normal_distribution.hpp>

#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "fill_with_draws.hpp"
#include "representable_scale.hpp"
#include "standard_normal.hpp"

namespace acda::uq {

Normal::Normal(double mean, double std) : mean_(mean), std_(std) {
  require_finite("normal.mean", mean);
  require_positive("normal.sigma", std);
  detail::require_representable_location("normal.mean", mean);
  detail::require_representable_scale("normal.sigma", to_text(std), "sigma", std, std::abs(mean));
}

std::string Normal::describe() const {
  return "normal:" + to_text(mean_) + "," + to_text(std_);
}

double Normal::pdf(double x) const {
  return detail::standard_normal_pdf((x - mean_) / std_) / std_;
}

double Normal::quantile(double probability) const {
  return mean_ + std_ * detail::standard_normal_quantile(probability);
}

void Normal::sample(Rng& rng, InputRow out) const {
  boost::random::normal_distribution<double> draw(mean_, std_);  // ziggurat: ~4 ns a draw
  detail::fill_with_draws(rng, out, draw);
}

RecurrenceCoefficients Normal::recurrence(int count) const {
  return affine_image(hermite_recurrence(count), mean_, std_);
}

}  // namespace acda::uq

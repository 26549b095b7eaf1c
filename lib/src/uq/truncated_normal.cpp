#include <algorithm>
#include <cmath>

#include "acda/error.hpp"
#include "acda/require.hpp"
#include "acda/uq/distributions.hpp"
#include "representable_scale.hpp"
#include "standard_normal.hpp"

namespace acda::uq {

namespace {
// z * phi(z), which is 0 at infinite z.
double z_times_pdf(double z) {
  return std::isinf(z) ? 0.0 : z * detail::standard_normal_pdf(z);
}
// Far in the upper tail the cdf loses its digits; work with the upper tail there.
bool upper_tail_side(double z) {
  return z > 0.0;
}
}  // namespace

TruncatedNormal::TruncatedNormal(double mean, double std, double lower, double upper,
                                 StieltjesOptions stieltjes)
    : mean_(mean), std_(std), lower_(lower), upper_(upper), stieltjes_(stieltjes) {
  require_finite("truncated_normal.mean", mean);
  require_positive("truncated_normal.sigma", std);
  detail::require_representable_location("truncated_normal.mean", mean);
  detail::require_representable_scale("truncated_normal.sigma", to_text(std), "sigma", std, std::abs(mean));
  if (std::isnan(lower))
    throw InvalidArgument("truncated_normal.lower", to_text(lower), "must be a number");
  if (std::isnan(upper))
    throw InvalidArgument("truncated_normal.upper", to_text(upper), "must be a number");
  if (!(lower < upper))
    throw InvalidArgument("truncated_normal.upper", to_text(upper), "must be > lower = " + to_text(lower));
  stieltjes.validate("truncated_normal.stieltjes.");
  const double alpha = (lower - mean) / std, beta = (upper - mean) / std;
  cdf_lower_ =
      upper_tail_side(alpha) ? detail::standard_normal_upper_tail(alpha) : detail::standard_normal_cdf(alpha);
  mass_ = upper_tail_side(alpha) ? cdf_lower_ - detail::standard_normal_upper_tail(beta)
                                 : detail::standard_normal_cdf(beta) - cdf_lower_;
  if (!(mass_ > 0.0))
    throw InvalidArgument(
        "truncated_normal.[lower, upper]", "[" + to_text(lower) + ", " + to_text(upper) + "]",
        "must hold a positive probability of N(" + to_text(mean) + ", " + to_text(std) + "^2)");
}

std::string TruncatedNormal::describe() const {
  return "truncated_normal:" + to_text(mean_) + "," + to_text(std_) + "," + to_text(lower_) + "," +
         to_text(upper_);
}

double TruncatedNormal::mean() const {
  const double alpha = (lower_ - mean_) / std_, beta = (upper_ - mean_) / std_;
  return mean_ + std_ * (detail::standard_normal_pdf(alpha) - detail::standard_normal_pdf(beta)) / mass_;
}

double TruncatedNormal::variance() const {
  const double alpha = (lower_ - mean_) / std_, beta = (upper_ - mean_) / std_;
  const double shift = (detail::standard_normal_pdf(alpha) - detail::standard_normal_pdf(beta)) / mass_;
  return std_ * std_ * (1.0 + (z_times_pdf(alpha) - z_times_pdf(beta)) / mass_ - shift * shift);
}

double TruncatedNormal::pdf(double x) const {
  if (x < lower_ || x > upper_)
    return 0.0;
  return detail::standard_normal_pdf((x - mean_) / std_) / (std_ * mass_);
}

double TruncatedNormal::quantile(double probability) const {
  const double alpha = (lower_ - mean_) / std_;
  const double z = upper_tail_side(alpha)
                       ? detail::standard_normal_upper_quantile(cdf_lower_ - probability * mass_)
                       : detail::standard_normal_quantile(cdf_lower_ + probability * mass_);
  return std::clamp(mean_ + std_ * z, lower_, upper_);
}

// The recurrence of u = (x - c) / std about the mode c, the point of [lower, upper] nearest the mean, then
// its affine image. In x itself a narrow distribution far from 0 (mean 1e8, std 3) has nodes that keep only
// a few digits of its width; in z = (x - mean) / std so does a narrow interval far from the mean (mean 6,
// std 1, [0, 1e-15]). Either way the panels' masses would never resolve. About c both keep their digits.
// With d = (c - mean) / std the density is phi(d + u) / phi(d) = exp(-u (d + u / 2)), 1 at the mode, so a
// far tail does not underflow; it is cut 40 from the mode, where it is below e^-800.
RecurrenceCoefficients TruncatedNormal::recurrence(int count) const {
  const double mode = std::clamp(mean_, lower_, upper_), d = (mode - mean_) / std_;
  const double lower = std::max((lower_ - mode) / std_, -40.0),
               upper = std::min((upper_ - mode) / std_, 40.0);
  const auto density = [d](double u) { return std::exp(-u * (d + 0.5 * u)); };
  return affine_image(discretised_stieltjes(density, lower, upper, count, stieltjes_), mode, std_);
}

}  // namespace acda::uq

#include "acda/estimation/climb_intention.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <boost/math/tools/minima.hpp>

#include "acda/error.hpp"
#include "acda/estimation/running_moments.hpp"
#include "acda/require.hpp"

namespace acda::estimation {

namespace {

/// The sample variance Var_L of the lag-L increments and their count n_L, L = 1..Lmax, over a flight of
/// `steps` steps.
struct LagMoments {
  std::vector<double> variances;
  std::vector<double> counts;
  int steps = 0;
};

/// q = exp(-lambda delta) of t = ln lambda.
double correlation_of(double log_switch_rate, double step_s) {
  return std::exp(-std::exp(log_switch_rate) * step_s);
}

/// E[sample Var_L] / (sigma^2 delta^2) for L = 1..Lmax: S_L(q), less what the sample mean takes. The mean of
/// the lag-L increments is about L times the flight's mean climb rate, whose variance is sigma^2 S_N(q) / N^2
/// over N steps; so the sample variance falls short of Var[D_L] by about L^2 sigma^2 delta^2 S_N(q) / N^2.
/// S_L / L^2 (the variance of a mean of L climb rates) falls with L, so each factor is > 0 for L < N.
std::vector<double> lag_factors(const LagMoments& lags, double q) {
  const double n = lags.steps;
  const double flight = climb_increment_variance_factor(lags.steps, q) / (n * n);
  std::vector<double> factors(lags.variances.size());
  for (std::size_t i = 0; i < factors.size(); ++i) {
    const double lag = static_cast<double>(i + 1);
    factors[i] = climb_increment_variance_factor(static_cast<int>(i) + 1, q) - lag * lag * flight;
  }
  return factors;
}

/// The weighted least-squares fit of Var_L = a s_L + b (a, b >= 0), s_L = lag_factors; `cost` its residual.
struct LinearFit {
  double a = 0.0, b = 0.0, cost = std::numeric_limits<double>::infinity();
};

LinearFit fit_for(const LagMoments& lags, const std::vector<double>& weights, double q) {
  const std::vector<double> s = lag_factors(lags, q);
  double sw = 0.0, sws = 0.0, swss = 0.0, swv = 0.0, swsv = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double w = weights[i], v = lags.variances[i];
    sw += w;
    sws += w * s[i];
    swss += w * s[i] * s[i];
    swv += w * v;
    swsv += w * s[i] * v;
  }
  auto cost_of = [&](double a, double b) {
    double cost = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double residual = lags.variances[i] - a * s[i] - b;
      cost += weights[i] * residual * residual;
    }
    return LinearFit{a, b, cost};
  };
  // The constrained optimum is the free one when feasible, else the better of the fits on a = 0 and b = 0
  // (each feasible: the variances are >= 0, the factors > 0).
  LinearFit best = cost_of(0.0, swv / sw);
  if (swss > 0.0) {
    const LinearFit no_noise = cost_of(swsv / swss, 0.0);
    if (no_noise.cost < best.cost)
      best = no_noise;
  }
  const double determinant = sw * swss - sws * sws;
  if (determinant > 0.0) {
    const double a = (sw * swsv - sws * swv) / determinant, b = (swss * swv - sws * swsv) / determinant;
    if (a >= 0.0 && b >= 0.0) {
      const LinearFit free = cost_of(a, b);
      if (free.cost <= best.cost)
        best = free;
    }
  }
  return best;
}

/// The best fit over the switch rates searched, and where: the profile over t = ln lambda on a coarse grid,
/// then Brent's method around its best point.
struct SwitchRateFit {
  double log_switch_rate = 0.0;
  bool at_an_end = false;  ///< the optimum at an end of the range: lambda not estimated
  LinearFit fit;
};

SwitchRateFit best_switch_rate(const LagMoments& lags, const std::vector<double>& weights, double step_s,
                               const ClimbIntentionOptions& options) {
  constexpr int kGrid = 40;
  const double t_min = std::log(options.min_switch_rate_per_s),
               t_max = std::log(options.max_switch_rate_per_s);
  const double spacing = (t_max - t_min) / (kGrid - 1);
  auto profile = [&](double t) { return fit_for(lags, weights, correlation_of(t, step_s)).cost; };
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kGrid; ++i) {
    const double cost = profile(t_min + spacing * i);
    if (cost < best_cost) {
      best_cost = cost;
      best = i;
    }
  }
  const double low = t_min + spacing * std::max(best - 1, 0);
  const double high = t_min + spacing * std::min(best + 1, kGrid - 1);
  SwitchRateFit result;
  result.log_switch_rate = boost::math::tools::brent_find_minima(profile, low, high, 40).first;
  result.at_an_end =
      result.log_switch_rate - t_min < 1e-3 * spacing || t_max - result.log_switch_rate < 1e-3 * spacing;
  result.fit = fit_for(lags, weights, correlation_of(result.log_switch_rate, step_s));
  return result;
}

}  // namespace

void ClimbIntentionOptions::validate(const std::string& prefix) const {
  if (max_lag_steps < 3 || max_lag_steps > 1000)
    throw InvalidArgument(prefix + "max_lag_steps", std::to_string(max_lag_steps), "must be in [3, 1000]");
  require_positive(prefix + "min_switch_rate_per_s", min_switch_rate_per_s);
  require_finite(prefix + "max_switch_rate_per_s", max_switch_rate_per_s);
  if (!(max_switch_rate_per_s > min_switch_rate_per_s))
    throw InvalidArgument(prefix + "max_switch_rate_per_s", to_text(max_switch_rate_per_s),
                          "must be > min_switch_rate_per_s = " + to_text(min_switch_rate_per_s));
  require_positive(prefix + "max_climb_rate_mps", max_climb_rate_mps);
  require_non_negative(prefix + "noise_allowance_m", noise_allowance_m);
}

double climb_increment_variance_factor(int lag_steps, double q) {
  if (lag_steps < 1)
    throw InvalidArgument("lag_steps", std::to_string(lag_steps), "must be >= 1");
  if (!(q >= 0.0 && q <= 1.0))
    throw InvalidArgument("q", to_text(q), "must be in [0, 1]");
  double sum = 0.0, power = 1.0;
  for (int m = 1; m < lag_steps; ++m) {
    power *= q;
    sum += (lag_steps - m) * power;
  }
  return lag_steps + 2.0 * sum;
}

model::VerticalMobility ClimbIntentionEstimate::to_vertical_mobility(
    const model::VerticalMobility& limits) const {
  if (!switch_rate_per_s)
    throw InvalidArgument(
        "climb_intention.switch_rate_per_s", "none",
        "must have been estimated (a climb-rate variance > 0, an optimum inside the range)");
  model::VerticalMobility vertical = limits;
  vertical.climb_rate_pdf = nullptr;
  vertical.climb_rate_mean_mps = climb_rate_mean_mps;
  vertical.climb_rate_std_mps = std::sqrt(climb_rate_variance);
  vertical.switch_rate_per_s = *switch_rate_per_s;
  vertical.validate("climb_intention.");
  return vertical;
}

ClimbIntentionEstimator::ClimbIntentionEstimator(double step_s, ClimbIntentionOptions options)
    : step_s_((require_positive("step_s", step_s), step_s)),
      options_((options.validate(), options)),
      jump_check_({.max_speed_mps = options.max_climb_rate_mps,
                   .step_s = step_s,
                   .noise_allowance_m = options.noise_allowance_m,
                   .recovery_after = 5},
                  "climb_intention.") {}

void ClimbIntentionEstimator::add_altitude(double altitude_m) {
  // The check takes positions: the altitude on a line.
  if (!std::isfinite(altitude_m) || !jump_check_.accept(Eigen::Vector2d(altitude_m, 0.0))) {
    if (!std::isfinite(altitude_m))
      add_missing();
    else
      altitudes_m_.push_back(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  altitudes_m_.push_back(altitude_m);
}

void ClimbIntentionEstimator::add_missing() {
  jump_check_.skip();
  altitudes_m_.push_back(std::numeric_limits<double>::quiet_NaN());
  ++missing_;
}

std::optional<ClimbIntentionEstimate> ClimbIntentionEstimator::estimate() const {
  const int max_lag = options_.max_lag_steps;
  std::vector<RunningMoments> increments(static_cast<std::size_t>(max_lag));
  const auto size = static_cast<std::ptrdiff_t>(altitudes_m_.size());
  for (std::ptrdiff_t k = 0; k < size; ++k) {
    if (std::isnan(altitudes_m_[static_cast<std::size_t>(k)]))
      continue;
    for (int lag = 1; lag <= max_lag && k + lag < size; ++lag)
      increments[static_cast<std::size_t>(lag - 1)].add(altitudes_m_[static_cast<std::size_t>(k + lag)] -
                                                        altitudes_m_[static_cast<std::size_t>(k)]);
  }
  LagMoments lags;
  lags.steps = static_cast<int>(altitudes_m_.size()) - 1;
  for (const RunningMoments& lag : increments) {
    if (lag.count() < 3)
      return std::nullopt;
    lags.variances.push_back(lag.variance());
    lags.counts.push_back(static_cast<double>(lag.count()));
  }
  // Weights n_L / Var_L^2: each lag's relative error alike (a variance's sampling spread grows with it). A
  // zero variance (a noise-free, constant climb) is floored so that the weight stays finite.
  const double largest = *std::max_element(lags.variances.begin(), lags.variances.end());
  const double floor = std::max(1e-12 * largest, std::numeric_limits<double>::min());
  std::vector<double> weights(lags.variances.size());
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double variance = std::max(lags.variances[i], floor);
    weights[i] = lags.counts[i] / (variance * variance);
  }
  const SwitchRateFit best = best_switch_rate(lags, weights, step_s_, options_);

  ClimbIntentionEstimate estimate;
  estimate.increments = increments.front().count();
  estimate.climb_rate_mean_mps = increments.front().mean() / step_s_;
  estimate.climb_rate_variance = best.fit.a / (step_s_ * step_s_);
  estimate.altitude_noise_variance_m2 = 0.5 * best.fit.b;
  if (best.fit.a > 0.0 && !best.at_an_end)
    estimate.switch_rate_per_s = std::exp(best.log_switch_rate);
  estimate.missing_steps = missing_;
  estimate.implausible_altitudes = jump_check_.refused();
  return estimate;
}

}  // namespace acda::estimation

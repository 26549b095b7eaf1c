#pragma once
// The remote UAV's vertical intention in 3-D flight (beyond the paper; Section IV's eqs. 28-34 do the
// horizontal maneuvers): the climb-rate pdf's mean and variance and the rate of its switches, from a GPS
// altitude track.
//
// Switch detection, as eqs. 28-34 do it for turn rates, fails here: the climb rate of one step, the
// difference of two altitudes with 2 m noise each, has 2.8 m/s of noise against a climb-rate spread of about
// 1 m/s. The estimator uses the structure of the increments instead. With the climb rate c_k in force over
// step k (vertical_mobility.hpp: fresh draws of mean mu, variance sigma^2 at Exp(lambda) times), the
// correlation of c_j and c_k is q^|j-k|, q = exp(-lambda delta), and the increment over L steps of the
// measured altitude, D_L = y_{k+L} - y_k, has
//   E[D_L] = mu delta L,   Var[D_L] = sigma^2 delta^2 S_L(q) + 2 r,
//   S_L(q) = L + 2 sum_{m=1}^{L-1} (L - m) q^m,
// r the GPS altitude's noise variance. The sample variances of D_1 .. D_Lmax are fitted by weighted least
// squares (weights n_L / Var_L^2, relative errors): linear in sigma^2 delta^2 and 2 r for a given q, q by
// Brent's method over the profile. The sample variances fall short of Var[D_L] by what their sample mean
// takes (the flight's mean climb rate), which the fit models. The altitude limits, which hold the altitude
// while the climb rate runs on, are not modelled.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "acda/estimation/position_jump_check.hpp"
#include "acda/model/vertical_mobility.hpp"

namespace acda::estimation {

/// The options of ClimbIntentionEstimator.
struct ClimbIntentionOptions {
  /// Lmax: the increments D_1 .. D_Lmax fitted, in [3, 1000]. Long enough to see the correlation die out
  /// (lambda delta Lmax well above 1), short enough that every lag has many increments.
  int max_lag_steps = 30;
  /// The switch rates searched (1/s): lambda in [min, max], 0 < min < max.
  double min_switch_rate_per_s = 1e-3;
  double max_switch_rate_per_s = 10.0;  ///< the upper end of the search
  /// An altitude farther from the last accepted one than this climb rate allows over the steps since, plus
  /// noise_allowance_m, is a GPS jump: it is dropped as a missing step and counted (> 0).
  double max_climb_rate_mps = 50.0;
  double noise_allowance_m = 20.0;  ///< >= 0: ten standard deviations of a 2-m GPS altitude
  /// Throws acda::InvalidArgument naming `prefix` + the field.
  void validate(const std::string& prefix = "climb_intention.") const;
};

/// The estimated vertical pdf parameters, with what they rest on.
struct ClimbIntentionEstimate {
  double climb_rate_mean_mps = 0.0;  ///< mu (m/s): the mean one-step increment over delta
  double climb_rate_variance = 0.0;  ///< sigma^2 (m^2/s^2), >= 0
  /// lambda (1/s) at the fit's optimum; empty when the fitted climb-rate variance is 0 (nothing switches
  /// that can be seen) or the optimum lies at an end of the search range.
  std::optional<double> switch_rate_per_s;
  double altitude_noise_variance_m2 = 0.0;  ///< r (m^2), >= 0: the GPS altitude's, as the fit sees it
  std::int64_t increments = 0;              ///< one-step increments behind mu (n_1)
  std::int64_t missing_steps = 0;           ///< steps without an altitude (denied, non-finite)
  std::int64_t implausible_altitudes = 0;   ///< altitudes refused as jumps

  /// The pdfs as a VerticalMobility: normal climb rates N(mu, sigma^2) switching at lambda, within the
  /// altitude limits of `limits`. Throws acda::InvalidArgument when lambda is empty.
  model::VerticalMobility to_vertical_mobility(const model::VerticalMobility& limits) const;
};

/// S_L(q) of the header's comment: Var[sum of L consecutive climb rates] / sigma^2. L >= 1, q in [0, 1].
double climb_increment_variance_factor(int lag_steps, double q);

/// Estimates a UAV's climb-rate pdf and switch rate from its GPS altitudes at a fixed step (see the header's
/// comment). Altitudes are kept (8 bytes a step); estimate() fits them all.
class ClimbIntentionEstimator {
 public:
  /// `step_s` > 0; validates `options` (throws acda::InvalidArgument naming the field).
  explicit ClimbIntentionEstimator(double step_s, ClimbIntentionOptions options = {});
  /// The GPS altitude of the next step (m); a non-finite one is a missing step, a jump (options) is refused.
  void add_altitude(double altitude_m);
  /// A step with no altitude (GPS denied): no increment spans it.
  void add_missing();
  /// The fit of what has been added; empty while some lag 1..Lmax has fewer than 3 increments.
  std::optional<ClimbIntentionEstimate> estimate() const;

 private:
  double step_s_;
  ClimbIntentionOptions options_;
  PositionJumpCheck jump_check_;
  std::vector<double> altitudes_m_;  // NaN where missing or refused
  std::int64_t missing_ = 0;
};

}  // namespace acda::estimation

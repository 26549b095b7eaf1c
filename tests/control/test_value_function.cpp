// The value function of eq. (25) against a brute-force Monte Carlo expectation of the same mapping (the
// at-most-one-switch law of the header, the RSSI from model::rssi_dbm, an implementation independent of
// learning::RssiModel), and its derivative against a central difference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/control/value_function.hpp"
#include "acda/error.hpp"
#include "acda/model/link.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::control {
namespace {

learning::RssiModel same_type_model() {
  learning::RssiModel model;
  model.remote_model = learning::RemoteAntennaModel::same_type;
  return model;
}

ValueInputs some_inputs() {
  ValueInputs in;
  in.local_state = model::UavState(0.0, 0.0, 0.2);
  in.local_maneuver = {12.0, 0.01};
  in.local_antenna_heading_rad = 0.4;
  in.remote_state = model::UavState(40.0, 10.0, -0.5);
  in.remote_maneuver = {13.0, -0.008};
  in.own_parameters = {12.0, -9.0, 0.25};
  return in;
}

/// sum_l alpha^l z_R[l] for one draw of the remote's future: the first switch at transition `first_switch`
/// (window.steps: never) to `new_maneuver`. With `tracking_limit` > 0 the antenna turns at `rate` on the
/// first step only, then towards the optimum of the remote on its current maneuver, at most at that rate.
double discounted_rssi(const ValueInputs& in, const model::LookAheadWindow& w, double rate, int first_switch,
                       const model::Maneuver& new_maneuver, double tracking_limit = 0.0) {
  const learning::RssiModel model = same_type_model();
  const model::AntennaInEnvironment own = model.own_antenna(in.own_parameters);
  model::AntennaInEnvironment remote = own;  // same type, at its optimum (shift 0, pointed along the LOS)
  remote.environment_shift_rad = 0.0;
  model::UavState local = in.local_state, far = in.remote_state, unswitched = in.remote_state;
  double heading = in.local_antenna_heading_rad, sum = 0.0, weight = 1.0;
  for (int l = 0; l <= w.steps; ++l) {
    if (tracking_limit > 0.0 && l >= 2) {  // the turn of step l - 1 -> l, towards the optimum at l
      const double target = std::atan2(unswitched.y() - local.y(), unswitched.x() - local.x()) +
                            in.own_parameters.environment_shift_rad;
      const double turn = in.local_maneuver.turn_rate_radps() * w.step_s;
      heading = std::clamp(model::wrap_angle(target - heading), turn - tracking_limit * w.step_s,
                           turn + tracking_limit * w.step_s) +
                heading;
    }
    const double remote_heading = model::optimal_antenna_heading(far.head<2>(), local.head<2>(), 0.0);
    sum += weight * model::rssi_dbm(model.link, {local.head<2>(), heading, &own},
                                    {far.head<2>(), remote_heading, &remote});
    weight *= w.discount;
    if (tracking_limit <= 0.0 || l == 0)
      heading += (rate + in.local_maneuver.turn_rate_radps()) * w.step_s;
    local = model::step_smooth_turn(local, in.local_maneuver, w.step_s);
    far = model::step_smooth_turn(far, l >= first_switch ? new_maneuver : in.remote_maneuver, w.step_s);
    unswitched = model::step_smooth_turn(unswitched, in.remote_maneuver, w.step_s);
  }
  return sum;
}

TEST(ValueFunction, EqualsBruteForceMonteCarloOfTheSameMapping) {
  const model::MobilityModel mobility;  // P = 0.5 per step: switching matters
  const LookAheadValueFunction value(ValueFunctionOptions{}, same_type_model(), mobility);
  const ValueInputs in = some_inputs();
  const PreparedValue prepared = value.prepare(in);
  const model::LookAheadWindow w;
  EXPECT_EQ(prepared.terms(), static_cast<std::size_t>((w.steps + 1) + 9 * w.steps * (w.steps + 1) / 2));

  Rng rng = make_stream(7, 0);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0),
      speed(mobility.speed_min_mps, mobility.speed_max_mps);
  boost::random::normal_distribution<double> curvature(mobility.curvature_mean_per_m,
                                                       mobility.curvature_std_per_m);
  const double p = mobility.switch_probability(w.step_s);
  for (double rate : {-0.3, 0.0, 0.2}) {
    const int draws = 200000;
    double sum = 0.0, squares = 0.0;
    for (int i = 0; i < draws; ++i) {
      int first_switch = 0;
      while (first_switch < w.steps && unit(rng) >= p)
        ++first_switch;
      const double y = discounted_rssi(in, w, rate, first_switch, {speed(rng), curvature(rng)});
      sum += y;
      squares += y * y;
    }
    const double mean = sum / draws;
    const double standard_error = std::sqrt((squares / draws - mean * mean) / (draws - 1));
    EXPECT_NEAR(prepared.value(rate), mean, 4.0 * standard_error)
        << "rate " << rate << ", se " << standard_error;
  }
}

TEST(ValueFunction, NoSwitchingIsTheDeterministicSum) {
  model::MobilityModel mobility;
  mobility.switch_rate_per_s = 0.0;
  const LookAheadValueFunction value(ValueFunctionOptions{}, same_type_model(), mobility);
  const ValueInputs in = some_inputs();
  EXPECT_NEAR(value.prepare(in).value(0.1), discounted_rssi(in, {}, 0.1, 5, {}), 1e-9);
}

ValueFunctionOptions tracking() {
  ValueFunctionOptions options;
  options.window_policy = WindowPolicy::kTrackOptimum;
  options.motor_limit_radps = 0.5;  // below the default limit, so that the tracking saturates on some rates
  return options;
}

TEST(ValueFunction, TrackedWindowWithoutSwitchingIsTheDeterministicRollout) {
  model::MobilityModel mobility;
  mobility.switch_rate_per_s = 0.0;
  const LookAheadValueFunction value(tracking(), same_type_model(), mobility);
  for (double heading : {0.4, 2.0, -2.9}) {  // near the optimum (about 0.49), far off, pointing backwards
    ValueInputs in = some_inputs();
    in.local_antenna_heading_rad = heading;
    const PreparedValue prepared = value.prepare(in);
    for (double rate : {-1.5, -0.3, 0.0, 0.1, 0.9})
      EXPECT_NEAR(prepared.value(rate), discounted_rssi(in, {}, rate, 5, {}, 0.5), 1e-9)
          << "heading " << heading << ", rate " << rate;
  }
}

TEST(ValueFunction, BothWindowPoliciesAgreeOnAOneStepWindow) {
  ValueFunctionOptions held, tracked = tracking();
  held.window.steps = tracked.window.steps = 1;
  const LookAheadValueFunction a(held, same_type_model(), model::MobilityModel{});
  const LookAheadValueFunction b(tracked, same_type_model(), model::MobilityModel{});
  for (double rate : {-1.0, 0.0, 0.7})
    EXPECT_DOUBLE_EQ(a.prepare(some_inputs()).value(rate), b.prepare(some_inputs()).value(rate));
}

// From pointing backwards the rollout's best first step turns the antenna round, one way or the other, by
// more than half the motor limit (the base policy then takes it the short way to the optimum): staying on
// the back lobe between the two nulls of eq. (11) is worth less.
TEST(ValueFunction, TrackedWindowTurnsAnAntennaPointingBackwardsRound) {
  model::MobilityModel mobility;
  mobility.switch_rate_per_s = 0.0;
  ValueInputs in = some_inputs();
  ValueFunctionOptions options;
  options.window_policy = WindowPolicy::kTrackOptimum;
  const LookAheadValueFunction value(options, same_type_model(), mobility);
  in.local_antenna_heading_rad = model::wrap_angle(value.prepare(in).optimal_heading_next_rad() + 2.8);
  const PreparedValue prepared = value.prepare(in);
  const double limit = options.motor_limit_radps;
  double best_rate = 0.0, best = -INFINITY;
  for (int i = -200; i <= 200; ++i) {
    const double rate = limit * i / 200.0;
    if (const double v = prepared.value(rate); v > best) {
      best = v;
      best_rate = rate;
    }
  }
  EXPECT_GT(std::abs(best_rate), 0.5 * limit);
  EXPECT_GT(best, prepared.value(0.0));
}

TEST(ValueFunction, DerivativeMatchesCentralDifference) {
  for (const ValueFunctionOptions& options : {ValueFunctionOptions{}, tracking()}) {
    const LookAheadValueFunction value(options, same_type_model(), model::MobilityModel{});
    const PreparedValue prepared = value.prepare(some_inputs());
    for (double rate : {-1.0, -0.2, 0.0, 0.3, 1.2}) {
      double derivative = 0.0;
      const double v = prepared.value_and_derivative(rate, derivative);
      EXPECT_DOUBLE_EQ(v, prepared.value(rate));
      const double h = 1e-6;
      EXPECT_NEAR(derivative, (prepared.value(rate + h) - prepared.value(rate - h)) / (2 * h), 1e-4)
          << to_string(options.window_policy) << " rate " << rate;
    }
  }
}

TEST(ValueFunction, DerivativeMatchesFiniteDifferencesAtEveryRateKinksOfTheMotorLimitIncluded) {
  // 401 rates across and beyond the motor limit. The tracked window clamps the base policy's rate at the
  // limit, so V has kinks: where the central difference straddles one, the analytic derivative is one of
  // the one-sided differences. Each rate is one or the other, and kinks are rare.
  for (const ValueFunctionOptions& options : {ValueFunctionOptions{}, tracking()}) {
    const LookAheadValueFunction value(options, same_type_model(), model::MobilityModel{});
    const PreparedValue prepared = value.prepare(some_inputs());
    const double limit = options.motor_limit_radps, h = 1e-6;
    int kinks = 0;
    for (int i = -200; i <= 200; ++i) {
      const double rate = 1.2 * limit * i / 200.0;
      double derivative = 0.0;
      prepared.value_and_derivative(rate, derivative);
      const double centre = (prepared.value(rate + h) - prepared.value(rate - h)) / (2 * h);
      const double right = (prepared.value(rate + h) - prepared.value(rate)) / h;
      const double left = (prepared.value(rate) - prepared.value(rate - h)) / h;
      const double tolerance = 1e-4 * (1.0 + std::abs(centre));
      if (std::abs(derivative - centre) <= tolerance)
        continue;
      ++kinks;
      EXPECT_TRUE(std::abs(derivative - right) <= 1e-3 * (1.0 + std::abs(right)) ||
                  std::abs(derivative - left) <= 1e-3 * (1.0 + std::abs(left)))
          << to_string(options.window_policy) << " rate " << rate << ": " << derivative << " against " << left
          << " / " << right;
    }
    EXPECT_LE(kinks, 20) << to_string(options.window_policy);
  }
}

TEST(ValueFunction, PointSetIsBuiltOnceWithTheChosenBackend) {
  ValueFunctionOptions options;
  uq::MpcmOptions mpcm;
  mpcm.default_points = 4;
  options.backend = std::make_shared<uq::MpcmBackend>(mpcm);
  const LookAheadValueFunction value(options, same_type_model(), model::MobilityModel{});
  EXPECT_EQ(value.new_maneuver_points().size(), 16);
  EXPECT_EQ(value.point_set_name(), "mpcm 4 per input");
}

TEST(ValueFunction, RejectsASwitchProbabilityAboveOne) {
  model::MobilityModel mobility;
  mobility.switch_rate_per_s = 2.0;
  EXPECT_THROW(LookAheadValueFunction(ValueFunctionOptions{}, same_type_model(), mobility), InvalidArgument);
}

}  // namespace
}  // namespace acda::control

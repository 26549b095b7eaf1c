// The 3-D shift filter: on data from its own linear model (a quadratic pattern, the line of sight level) its
// estimate is the Bayesian posterior: the normalised error e' P^-1 e over 500 seeds averages 2 (a
// chi-square of two degrees; bound 5 standard errors); an axis held on the line of sight tells nothing of
// the shifts; an axis across +-pi is the offset it is; a new link forgets only c; the gate drops a sample 20
// dB off and NaN is dropped; bad options refused; the curvature is the pattern's secant.
#include "acda/estimation/pointing_shift_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>
#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_int_distribution.hpp>

#include "../support/rejected_field.hpp"
#include "acda/model/angles.hpp"
#include "acda/random.hpp"

namespace acda::estimation {
namespace {

PointingShiftFilterOptions exact_model() {
  PointingShiftFilterOptions options;
  options.offset_drift_db = 0.0;  // the data's c is constant
  options.gate_sigmas = 0.0;
  return options;
}

TEST(PointingShiftFilter, ItsPosteriorIsConsistentOnItsOwnModel) {
  const PointingShiftFilterOptions options = exact_model();
  const double kappa = options.curvature_db_per_rad2, noise = options.rssi_noise_std_db;
  const int seeds = 500;
  double sum = 0.0;
  for (int seed = 0; seed < seeds; ++seed) {
    Rng rng = make_stream(static_cast<std::uint64_t>(seed), 31);
    boost::random::normal_distribution<double> standard(0.0, 1.0);
    boost::random::uniform_int_distribution<int> direction(0, 3);
    // The truth drawn from the filter's prior: N(0, max^2 / 3) each.
    const double azimuth_draw = standard(rng);
    const double elevation_draw = standard(rng);
    const double d_az = azimuth_draw * options.max_azimuth_shift_rad / std::sqrt(3.0);
    const double d_el = elevation_draw * options.max_elevation_shift_rad / std::sqrt(3.0);
    PointingShiftFilter filter(options);
    const model::Pointing line_of_sight{0.4, 0.0};
    for (int k = 0; k < 1000; ++k) {  // enough that the data, not the prior, set the posterior
      const int probe = direction(rng);
      const double p = probe == 0 ? 0.15 : probe == 2 ? -0.15 : 0.0;
      const double q = probe == 1 ? 0.15 : probe == 3 ? -0.15 : 0.0;
      const double angle_squared = (p - d_az) * (p - d_az) + (q - d_el) * (q - d_el);
      const double measured = 26.0 - kappa * angle_squared + noise * standard(rng);
      filter.update({line_of_sight.azimuth_rad + p, q}, line_of_sight, measured);
    }
    const Eigen::Vector2d error(filter.shift().azimuth_rad - d_az, filter.shift().elevation_rad - d_el);
    sum += error.dot(filter.shift_covariance().inverse() * error);
  }
  EXPECT_NEAR(sum / seeds, 2.0, 5.0 * 2.0 / std::sqrt(seeds));
}

TEST(PointingShiftFilter, AnAxisHeldOnTheLineOfSightTellsNothingOfTheShifts) {
  PointingShiftFilter filter(exact_model());
  const Eigen::Matrix2d prior = filter.shift_covariance();
  for (int k = 0; k < 100; ++k)
    filter.update({1.0, 0.2}, {1.0, 0.2}, 20.0 + (k % 2 == 0 ? 1.0 : -1.0));
  EXPECT_EQ(filter.shift().azimuth_rad, 0.0);
  EXPECT_EQ(filter.shift().elevation_rad, 0.0);
  EXPECT_EQ(filter.shift_covariance(), prior);
  EXPECT_EQ(filter.samples(), 100);
}

TEST(PointingShiftFilter, ANewLinkForgetsOnlyTheOffset) {
  PointingShiftFilter filter(exact_model());
  for (int k = 0; k < 40; ++k)
    filter.update({0.1 * ((k % 3) - 1), 0.05 * ((k % 2) * 2 - 1)}, {0.0, 0.0}, 25.0 - 0.1 * k);
  const model::Pointing shift = filter.shift();
  const Eigen::Matrix2d covariance = filter.shift_covariance();
  filter.forget_offset();
  EXPECT_EQ(filter.shift().azimuth_rad, shift.azimuth_rad);
  EXPECT_EQ(filter.shift().elevation_rad, shift.elevation_rad);
  EXPECT_EQ(filter.shift_covariance(), covariance);
}

TEST(PointingShiftFilter, AnAxisAcrossPlusMinusPiIsTheSameOffset) {
  // The same offsets of the axis from the line of sight, about azimuth 0 and about pi - 0.01 where the axis
  // lies across +-pi: the same estimate (to the rounding of the wrap).
  PointingShiftFilter about_zero(exact_model()), across(exact_model());
  for (int k = 0; k < 40; ++k) {
    const double offset = 0.02 + 0.06 * ((k % 3) - 1), measured = 25.0 - 2.0 * offset;
    about_zero.update({offset, 0.0}, {0.0, 0.0}, measured);
    across.update({model::wrap_angle(M_PI - 0.01 + offset), 0.0}, {M_PI - 0.01, 0.0}, measured);
  }
  EXPECT_NEAR(across.shift().azimuth_rad, about_zero.shift().azimuth_rad, 1e-9);
  EXPECT_NEAR(across.shift_covariance()(0, 0), about_zero.shift_covariance()(0, 0), 1e-12);
}

TEST(PointingShiftFilter, TheGateDropsAnOutlierAndNanIsDropped) {
  PointingShiftFilterOptions options;
  options.offset_drift_db = 0.0;
  PointingShiftFilter filter(options);
  for (int k = 0; k < 30; ++k)
    filter.update({0.05 * ((k % 3) - 1), 0.0}, {0.0, 0.0}, 25.0);
  const model::Pointing before = filter.shift();
  filter.update({0.05, 0.0}, {0.0, 0.0}, 5.0);  // 20 dB below: the other end looks away
  filter.update({0.05, 0.0}, {0.0, 0.0}, NAN);
  EXPECT_EQ(filter.gated(), 1);
  EXPECT_EQ(filter.rejected(), 1);
  EXPECT_EQ(filter.samples(), 30);
  EXPECT_EQ(filter.shift().azimuth_rad, before.azimuth_rad);
}

TEST(PointingShiftFilter, BadOptionsAreRefused) {
  using testing_support::rejected_field;
  const auto field = [](auto&& change) {
    PointingShiftFilterOptions options;
    change(options);
    return rejected_field([&] { PointingShiftFilter filter(options); });
  };
  EXPECT_EQ(field([](auto& o) { o.max_azimuth_shift_rad = 4.0; }), "shift_filter.max_azimuth_shift_rad");
  EXPECT_EQ(field([](auto& o) { o.max_elevation_shift_rad = M_PI / 2; }),
            "shift_filter.max_elevation_shift_rad");
  EXPECT_EQ(field([](auto& o) { o.curvature_db_per_rad2 = 0.0; }), "shift_filter.curvature_db_per_rad2");
  EXPECT_EQ(field([](auto& o) { o.rssi_noise_std_db = NAN; }), "shift_filter.rssi_noise_std_db");
  EXPECT_EQ(field([](auto& o) { o.offset_drift_db = -1.0; }), "shift_filter.offset_drift_db");
  EXPECT_EQ(field([](auto& o) { o.gate_sigmas = -1.0; }), "shift_filter.gate_sigmas");
  EXPECT_THROW(quadratic_gain_curvature(model::AntennaPattern{}, 0.0), InvalidArgument);
}

TEST(PointingShiftFilter, TheCurvatureIsThePatternsSecant) {
  const model::AntennaPattern pattern;
  const double kappa = quadratic_gain_curvature(pattern, 0.2);
  EXPECT_NEAR(pattern.gain_max_dbi - kappa * 0.04, pattern.gain_dbi(0.2), 1e-12);
  // Near the axis the pattern is quadratic: the secants at 0.05 and 0.2 rad agree within 1 %.
  EXPECT_NEAR(quadratic_gain_curvature(pattern, 0.05) / kappa, 1.0, 0.01);
}

}  // namespace
}  // namespace acda::estimation

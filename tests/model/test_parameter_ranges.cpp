// The physical ranges of the model's parameters (acda/parameter_ranges.hpp): ValueRange's interval and text,
// and each model's validate() refusing a value just past its range, naming the field, the value and the
// range, while the range's own ends pass.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "../support/rejected_field.hpp"
#include "acda/model/gps.hpp"
#include "acda/model/link.hpp"
#include "acda/model/mobility.hpp"
#include "acda/parameter_ranges.hpp"
#include "acda/uq/distributions.hpp"

namespace acda {
namespace {

using testing_support::rejected_field;

TEST(ValueRange, OpenAndClosedEndsAndNaN) {
  const ValueRange closed{.lo = -50.0, .hi = 60.0};
  EXPECT_TRUE(closed.contains(-50.0));
  EXPECT_TRUE(closed.contains(60.0));
  EXPECT_FALSE(closed.contains(std::nextafter(60.0, 100.0)));
  EXPECT_FALSE(closed.contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(closed.contains(std::numeric_limits<double>::infinity()));
  const ValueRange half_open{.lo = 0.0, .hi = 300.0, .lo_open = true};
  EXPECT_FALSE(half_open.contains(0.0));
  EXPECT_TRUE(half_open.contains(1e-300));
  EXPECT_EQ(closed.text(), "[-50, 60]");
  EXPECT_EQ(half_open.text(), "(0, 300]");
}

TEST(ValueRange, AnglesArePrintedInMultiplesOfPiAndCheckedInRadians) {
  EXPECT_EQ(ranges::kHeadingRad.text(), "[-4 pi, 4 pi]");
  EXPECT_EQ(ranges::kEnvironmentShiftRad.text(), "[-pi, pi]");
  EXPECT_EQ(ranges::kAntennaOffsetRad.text(), "[0, pi/2)");
  EXPECT_EQ(ranges::kInitialHeadingStdRad.text(), "(0, 2 pi]");
  EXPECT_TRUE(ranges::kHeadingRad.contains(4.0 * model::kPi));
  EXPECT_FALSE(ranges::kHeadingRad.contains(std::nextafter(4.0 * model::kPi, 20.0)));
  EXPECT_FALSE(ranges::kAntennaOffsetRad.contains(0.5 * model::kPi));
  EXPECT_TRUE(ranges::kAntennaOffsetRad.contains(std::nextafter(0.5 * model::kPi, 0.0)));
}

TEST(ValueRange, RequireInNamesFieldValueAndRange) {
  try {
    require_in("link.tx_power_dbm", 1e308, ranges::kTxPowerDbm);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), "link.tx_power_dbm = 1e+308: must be in [-50, 60]");
  }
  try {
    require_in("antenna.element_count", 1000000000, ranges::kElementCount);
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_EQ(std::string(e.what()), "antenna.element_count = 1000000000: must be in [1, 256]");
  }
}

// Sets one field to `value` on a default object and returns the field validate() rejects ("" when none).
template <class Object, class Set>
std::string rejected_with(Set&& set, double value) {
  Object object;
  set(object, value);
  return rejected_field([&] { object.validate("p."); });
}

TEST(ParameterRanges, LinkRefusesPastItsRangesAndTakesTheirEnds) {
  const auto power = [](model::LinkBudget& l, double v) { l.tx_power_dbm = v; };
  const auto frequency = [](model::LinkBudget& l, double v) { l.carrier_frequency_hz = v; };
  EXPECT_EQ(rejected_with<model::LinkBudget>(power, 60.0), "");
  EXPECT_EQ(rejected_with<model::LinkBudget>(power, -50.0), "");
  EXPECT_EQ(rejected_with<model::LinkBudget>(power, 60.5), "p.tx_power_dbm");
  EXPECT_EQ(rejected_with<model::LinkBudget>(power, -INFINITY), "p.tx_power_dbm");
  EXPECT_EQ(rejected_with<model::LinkBudget>(frequency, 3e11), "");
  EXPECT_EQ(rejected_with<model::LinkBudget>(frequency, 3.1e11), "p.carrier_frequency_hz");
  EXPECT_EQ(rejected_with<model::LinkBudget>(frequency, 9e5), "p.carrier_frequency_hz");
}

TEST(ParameterRanges, AntennaRefusesAbsurdArraysGainsAndShifts) {
  const auto count = [](model::AntennaInEnvironment& a, double v) {
    a.pattern.element_count = static_cast<int>(v);
  };
  const auto gain = [](model::AntennaInEnvironment& a, double v) { a.pattern.gain_max_dbi = v; };
  const auto shift = [](model::AntennaInEnvironment& a, double v) { a.environment_shift_rad = v; };
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(count, 256), "");
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(count, 257), "p.element_count");
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(count, 0), "p.element_count");
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(gain, 50.0), "");
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(gain, 1e308), "p.gain_max_dbi");
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(shift, model::kPi), "");
  EXPECT_EQ(rejected_with<model::AntennaInEnvironment>(shift, 1e20), "p.environment_shift_rad");
}

TEST(ParameterRanges, MobilityRefusesAbsurdSpeedsCurvaturesRatesAndPdfs) {
  const auto speed = [](model::MobilityModel& m, double v) { m.speed_max_mps = v; };
  const auto spread = [](model::MobilityModel& m, double v) { m.curvature_std_per_m = v; };
  const auto mean = [](model::MobilityModel& m, double v) { m.curvature_mean_per_m = v; };
  const auto rate = [](model::MobilityModel& m, double v) { m.switch_rate_per_s = v; };
  EXPECT_EQ(rejected_with<model::MobilityModel>(speed, 300.0), "");
  EXPECT_EQ(rejected_with<model::MobilityModel>(speed, 1e308), "p.speed_max_mps");
  EXPECT_EQ(rejected_with<model::MobilityModel>(spread, 0.0), "");  // a fixed curvature flies
  EXPECT_EQ(rejected_with<model::MobilityModel>(spread, 1e6), "p.curvature_std_per_m");
  EXPECT_EQ(rejected_with<model::MobilityModel>(mean, -1.0), "");
  EXPECT_EQ(rejected_with<model::MobilityModel>(mean, -1.5), "p.curvature_mean_per_m");
  EXPECT_EQ(rejected_with<model::MobilityModel>(rate, 100.0), "");
  EXPECT_EQ(rejected_with<model::MobilityModel>(rate, 1e9), "p.switch_rate_per_s");
  model::MobilityModel pdfs;
  pdfs.speed_pdf = std::make_shared<uq::Uniform>(0.0, 1e6);
  EXPECT_EQ(rejected_field([&] { pdfs.validate("p."); }), "p.speed_pdf");
  pdfs.speed_pdf = nullptr;
  pdfs.curvature_pdf = std::make_shared<uq::Normal>(0.0, 2.0);
  EXPECT_EQ(rejected_field([&] { pdfs.validate("p."); }), "p.curvature_pdf");
  pdfs.curvature_pdf = std::make_shared<uq::Normal>(0.0, 0.5);
  EXPECT_EQ(rejected_field([&] { pdfs.validate("p."); }), "");
}

TEST(ParameterRanges, GpsRefusesAbsurdNoiseAndWindowEnds) {
  model::GpsModel gps;
  gps.noise_std_m = 1e308;
  EXPECT_EQ(rejected_field([&] { gps.validate("p."); }), "p.noise_std_m");
  gps.noise_std_m = 1.0;
  gps.denied_windows = {{10.0, 1e7}};
  EXPECT_EQ(rejected_field([&] { gps.validate("p."); }), "");
  gps.denied_windows = {{10.0, 1e308}};
  EXPECT_EQ(rejected_field([&] { gps.validate("p."); }), "p.denied_windows[0].end_s");
}

}  // namespace
}  // namespace acda

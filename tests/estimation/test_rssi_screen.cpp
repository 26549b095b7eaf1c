// The RSSI stream's outlier screen (rssi_screen.hpp): a Hampel identifier on the running median.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "../support/rejected_field.hpp"
#include "acda/estimation/rssi_screen.hpp"

namespace acda::estimation {
namespace {

std::vector<bool> admitted(RssiScreen& screen, const std::vector<double>& values) {
  std::vector<bool> used;
  for (double value : values)
    used.push_back(screen.admit(value));
  return used;
}

TEST(RssiScreen, DropsASpikeAndADipFarFromTheRunningMedian) {
  RssiScreen screen(RssiScreenOptions{.window = 5, .threshold_db = 20.0});
  // Noise of a few dB around -45 dBm, then +50 and -50 dB outliers, one value apart.
  const std::vector<double> stream = {-45, -47, -44, -46, 5, -45, -95, -43, -46};
  const std::vector<bool> expected = {true, true, true, true, false, true, false, true, true};
  EXPECT_EQ(admitted(screen, stream), expected);
  EXPECT_EQ(screen.screened(), 2);
}

TEST(RssiScreen, AdmitsEverythingUntilThreeValuesAndAtTheThreshold) {
  const RssiScreenOptions options{.window = 5, .threshold_db = 20.0};
  RssiScreen at(options), beyond(options);
  EXPECT_EQ(admitted(at, {-45, 0, -90}), (std::vector<bool>{true, true, true}));
  admitted(beyond, {-45, 0, -90});
  // The median of {-45, 0, -90} is -45: exactly 20 dB from it is admitted, 20.5 dB is not.
  EXPECT_TRUE(at.admit(-25.0));
  EXPECT_FALSE(beyond.admit(-24.5));
}

TEST(RssiScreen, FollowsALastingStepAfterHalfTheWindow) {
  RssiScreen screen(RssiScreenOptions{.window = 5, .threshold_db = 20.0});
  admitted(screen, {-45, -45, -45, -45, -45});
  // A lasting 30-dB drop: dropped while the old level holds the median (2 of 5 new), then followed.
  EXPECT_EQ(admitted(screen, {-75, -75, -75, -75}), (std::vector<bool>{false, false, false, true}));
}

TEST(RssiScreen, ResetForgetsTheValuesButNotTheCount) {
  RssiScreen screen;
  admitted(screen, {-45, -45, -45, 10});
  EXPECT_EQ(screen.screened(), 1);
  screen.reset();
  EXPECT_TRUE(screen.admit(10.0));  // a new flight: nothing to compare with
  EXPECT_EQ(screen.screened(), 1);
}

std::string field_rejected(const RssiScreenOptions& options) {
  return testing_support::rejected_field([&] { options.validate("rssi.screen."); });
}

TEST(RssiScreen, OptionsOutOfRangeNameTheirField) {
  EXPECT_EQ(field_rejected(RssiScreenOptions{}), "");
  EXPECT_EQ(field_rejected(RssiScreenOptions{.window = 2}), "rssi.screen.window");
  EXPECT_EQ(field_rejected(RssiScreenOptions{.window = 102}), "rssi.screen.window");
  EXPECT_EQ(field_rejected(RssiScreenOptions{.threshold_db = 0.0}), "rssi.screen.threshold_db");
  EXPECT_EQ(field_rejected(RssiScreenOptions{.threshold_db = std::numeric_limits<double>::quiet_NaN()}),
            "rssi.screen.threshold_db");
}

}  // namespace
}  // namespace acda::estimation

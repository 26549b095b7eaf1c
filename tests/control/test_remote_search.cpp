// The search for a lost remote: when it starts (a jump beyond the remote's reach and the estimate's
// spread), the slots that keep the two UAVs from scanning at once, the full circle and its strongest
// heading, the cooldown; the range from the RSSI against eq. (10) itself.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "../support/rejected_field.hpp"
#include "acda/control/remote_search.hpp"
#include "acda/model/angles.hpp"
#include "acda/model/link.hpp"

namespace acda::control {
namespace {

constexpr double kSpeed = 15.0;  // the remote's largest speed, m/s; steps of 1 s

RemoteSearchOptions searching(int slot = 0) {
  RemoteSearchOptions options;
  options.spread_sigmas = 4.0;
  options.floor_m = 60.0;
  options.slot = slot;
  return options;
}

/// Feeds an estimate flying +x at 12 m/s with spread `spread` for steps [from, to).
void fly(RemoteSearch& search, long from, long to, double spread) {
  for (long k = from; k < to; ++k)
    ASSERT_EQ(search.step(k, Eigen::Vector2d(12.0 * k, 0.0), spread, kSpeed, 1.0, 0.0, -40.0).kind,
              SearchCommand::Kind::kNone)
        << k;
}

TEST(RemoteSearch, OffDoesNothingWhateverTheEstimateDoes) {
  RemoteSearch search;
  for (long k = 0; k < 20; ++k)
    EXPECT_EQ(search.step(k, Eigen::Vector2d(1e4 * k, 0.0), 1.0, kSpeed, 1.0, 0.0, -40.0).kind,
              SearchCommand::Kind::kNone);
  EXPECT_EQ(search.scans(), 0);
}

/// What the search wants after steps 0-4 of `fly` at spread `spread` and then a step of `jump_m`.
SearchCommand::Kind after_a_jump(double spread, double jump_m) {
  RemoteSearch search(searching());
  fly(search, 0, 5, spread);
  return search.step(5, Eigen::Vector2d(48.0 + jump_m, 0.0), spread, kSpeed, 1.0, 0.0, -40.0).kind;
}

// The reach is the remote's 15 m plus max(60 m, 4 spreads): 75 m at a spread of 1 m (the floor decides),
// 415 m at 100 m (a far remote's estimate, which one RSSI value moves by hundreds of metres). Step 5 is
// outside slot 0, so a loss shows as a hold.
TEST(RemoteSearch, StartsOnAJumpBeyondTheRemotesReachAndItsSpread) {
  EXPECT_EQ(after_a_jump(1.0, 74.0), SearchCommand::Kind::kNone);
  EXPECT_EQ(after_a_jump(1.0, 76.0), SearchCommand::Kind::kHold);
  EXPECT_EQ(after_a_jump(100.0, 414.0), SearchCommand::Kind::kNone);
  EXPECT_EQ(after_a_jump(100.0, 416.0), SearchCommand::Kind::kHold);
}

// Lost at step 5: UAV 1 (slot 0) scans at steps 8-11, UAV 2 (slot 1) at steps 12-15, each holding before;
// the RSSI peaks at the third heading of the circle.
TEST(RemoteSearch, ScansAFullCircleInItsOwnSlotAndReturnsTheStrongestHeading) {
  for (int slot : {0, 1}) {
    RemoteSearch search(searching(slot));
    fly(search, 0, 5, 1.0);
    const long start = slot == 0 ? 8 : 12;
    double heading = 0.3;
    std::vector<double> scanned;
    SearchCommand command;
    for (long k = 5; k < start + 4; ++k) {
      const Eigen::Vector2d estimate(1000.0, 0.0);  // 5: a jump from 48 m
      const bool scanning = k >= start;
      const double rssi = scanning && k - start == 2 ? -55.0 : -70.0 - (k - start);
      command = search.step(k, estimate, 1.0, kSpeed, 1.0, heading, rssi);
      if (!scanning) {
        EXPECT_EQ(command.kind, SearchCommand::Kind::kHold) << "slot " << slot << " step " << k;
        continue;
      }
      scanned.push_back(heading);
      if (k < start + 3) {
        ASSERT_EQ(command.kind, SearchCommand::Kind::kTurn) << "slot " << slot << " step " << k;
        EXPECT_DOUBLE_EQ(command.target_heading_rad, heading + 0.5 * model::kPi);
        heading = command.target_heading_rad;
      }
    }
    EXPECT_EQ(command.kind, SearchCommand::Kind::kNone);
    ASSERT_TRUE(command.strongest_heading_rad.has_value());
    EXPECT_DOUBLE_EQ(*command.strongest_heading_rad, model::wrap_angle(0.3 + model::kPi));
    EXPECT_DOUBLE_EQ(command.strongest_rssi_dbm, -55.0);
    EXPECT_EQ(scanned.size(), 4u);
    EXPECT_EQ(search.scans(), 1);
  }
}

TEST(RemoteSearch, NoNewSearchDuringTheCooldownAndNoneFromTheCallersOwnMove) {
  RemoteSearchOptions options = searching();
  options.cooldown_steps = 8;
  RemoteSearch search(options);
  fly(search, 0, 5, 1.0);
  ASSERT_EQ(search.step(5, Eigen::Vector2d(1000.0, 0.0), 1.0, kSpeed, 1.0, 0.0, -40.0).kind,
            SearchCommand::Kind::kHold);
  SearchCommand command;
  for (long k = 6; k < 12; ++k)
    command = search.step(k, Eigen::Vector2d(1000.0, 0.0), 1.0, kSpeed, 1.0, 0.0, -60.0);
  ASSERT_TRUE(command.strongest_heading_rad.has_value());     // scanned at 8-11
  search.moved_estimate(Eigen::Vector2d(-500.0, 0.0), 50.0);  // the caller put the estimate there
  for (long k = 12; k < 19; ++k)                              // jumps of 2 km a step, within the cooldown
    EXPECT_EQ(
        search.step(k, Eigen::Vector2d(-500.0 + 2000.0 * (k - 11), 0.0), 1.0, kSpeed, 1.0, 0.0, -60.0).kind,
        SearchCommand::Kind::kNone)
        << k;
  EXPECT_EQ(search.step(19, Eigen::Vector2d(5e4, 0.0), 1.0, kSpeed, 1.0, 0.0, -60.0).kind,
            SearchCommand::Kind::kHold);
}

TEST(RemoteSearch, NonFiniteRssiIsSkippedAndNonFiniteEstimatesStartNothing) {
  RemoteSearch search(searching());
  fly(search, 0, 5, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(search.step(5, Eigen::Vector2d(nan, 0.0), 1.0, kSpeed, 1.0, 0.0, -40.0).kind,
            SearchCommand::Kind::kNone);
  ASSERT_EQ(search.step(6, Eigen::Vector2d(1000.0, 0.0), 1.0, kSpeed, 1.0, 0.0, -40.0).kind,
            SearchCommand::Kind::kHold);
  SearchCommand command;
  double heading = -1.0;
  for (long k = 7; k < 12; ++k) {
    command = search.step(k, Eigen::Vector2d(1000.0, 0.0), 1.0, kSpeed, 1.0, heading, nan);
    if (command.kind == SearchCommand::Kind::kTurn)
      heading = command.target_heading_rad;
  }
  ASSERT_TRUE(command.strongest_heading_rad.has_value());
  EXPECT_DOUBLE_EQ(*command.strongest_heading_rad, -1.0);  // no finite value: the first heading
  EXPECT_TRUE(std::isnan(command.strongest_rssi_dbm));
}

// eq. (10) itself (model::rssi_dbm, both antennas on their axes) at 100 m and at the range sought.
TEST(RemoteSearch, RangeFromRssiInvertsTheLinkBudget) {
  const model::LinkBudget link;
  const model::AntennaInEnvironment antenna;
  const auto rssi_at = [&](double range_m) {
    return model::rssi_dbm(link, {Eigen::Vector2d::Zero(), 0.0, &antenna},
                           {Eigen::Vector2d(range_m, 0.0), model::kPi, &antenna});
  };
  for (double range : {7.0, 40.0, 350.0, 4000.0})
    EXPECT_NEAR(range_from_rssi_m(rssi_at(range), rssi_at(100.0), 100.0), range, 1e-9 * range) << range;
  EXPECT_DOUBLE_EQ(range_from_rssi_m(rssi_at(1e5), rssi_at(100.0), 100.0), 5000.0);
  EXPECT_DOUBLE_EQ(range_from_rssi_m(rssi_at(1.0), rssi_at(100.0), 100.0), 5.0);
  EXPECT_DOUBLE_EQ(range_from_rssi_m(std::numeric_limits<double>::quiet_NaN(), -40.0, 100.0), 100.0);
}

TEST(RemoteSearch, RejectsOptionsNamingTheField) {
  const auto field_of = [](const RemoteSearchOptions& options) {
    return testing_support::rejected_field([&] { options.validate("search."); });
  };
  RemoteSearchOptions options;
  options.spread_sigmas = -1.0;
  EXPECT_EQ(field_of(options), "search.spread_sigmas");
  options = {};
  options.floor_m = 0.0;
  EXPECT_EQ(field_of(options), "search.floor_m");
  options = {};
  options.scan_steps = 1;
  EXPECT_EQ(field_of(options), "search.scan_steps");
  options = {};
  options.slot = 2;
  EXPECT_EQ(field_of(options), "search.slot");
  options = {};
  options.cooldown_steps = -1;
  EXPECT_EQ(field_of(options), "search.cooldown_steps");
}

}  // namespace
}  // namespace acda::control

// Bad measurement streams through every remote estimator (issue 7): NaN and Inf values, GPS jumps of 5 km,
// RSSI outliers of +-50 dB, a 10-minute gap, a lasting GPS offset. Each run must keep every state finite and
// every covariance positive definite, count what was injected, and return near the clean run's error.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "bad_streams.hpp"

namespace acda::hardening {
namespace {

using estimation::MeasurementMode;
using estimation::RemoteObservation;
using Observations = std::vector<RemoteObservation>;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const Eigen::Vector2d kJump_m(5000.0, 0.0);
// Injection steps (indices of the observations, step i + 1), apart by more than the gate's recovery count.
const std::vector<std::size_t> kBadSteps = {12, 20, 28};
// The error after the last bad step is compared from here on (a few steps to settle).
constexpr std::size_t kSettled = 34;

const Flight& flight() {
  static const Flight f = make_flight(7, 60.0);
  return f;
}

struct Case {
  std::string estimator;
  MeasurementMode mode;
};
std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.estimator + "_" + estimation::to_string(info.param.mode);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)))
      c = '_';
  return name;
}

class BadStream : public testing::TestWithParam<Case> {
 protected:
  bool uses_gps() const { return GetParam().mode != MeasurementMode::kRssi; }
  bool uses_rssi() const {
    return GetParam().mode != MeasurementMode::kGps && GetParam().estimator != "raw gps";
  }
  EstimatorRun run_with(const std::function<void(Observations&)>& corrupt) const {
    return run_estimator(flight(), GetParam().estimator, GetParam().mode, corrupt);
  }
  const EstimatorRun& clean() const {
    static std::map<std::string, EstimatorRun> runs;
    const std::string key = GetParam().estimator + estimation::to_string(GetParam().mode);
    if (!runs.contains(key))
      runs.emplace(key, run_estimator(flight(), GetParam().estimator, GetParam().mode));
    return runs.at(key);
  }
  /// Sound, counted and back near the clean run: the error after the bad stream within 1 m + 50 % of the
  /// clean run's over the same steps.
  void expect_recovered(const EstimatorRun& bad) const {
    EXPECT_TRUE(bad.all_finite);
    EXPECT_TRUE(bad.all_positive_definite);
    const std::size_t end = bad.error_m.size();
    EXPECT_LE(bad.mean_error_m(kSettled, end), 1.0 + 1.5 * clean().mean_error_m(kSettled, end));
  }
  /// Replaces each bad step's GPS / RSSI by `gps` / `rssi` when the mode has them.
  std::function<void(Observations&)> at_bad_steps(std::function<void(Eigen::Vector2d&)> gps,
                                                  std::function<void(double&)> rssi) const {
    return [=](Observations& o) {
      for (std::size_t k : kBadSteps) {
        if (gps && o[k].gps_m)
          gps(*o[k].gps_m);
        if (rssi && o[k].rssi_dbm)
          rssi(*o[k].rssi_dbm);
      }
    };
  }
  long injected_gps() const { return uses_gps() ? static_cast<long>(kBadSteps.size()) : 0; }
  long injected_rssi() const {
    return GetParam().mode != MeasurementMode::kGps ? static_cast<long>(kBadSteps.size()) : 0;
  }
};

TEST_P(BadStream, CleanStreamHasNoFalseGating) {
  // The gate's probability is 1e-12 per part: over 59 steps x 2 parts P(any false gating) < 1.2e-10.
  EXPECT_TRUE(clean().all_finite);
  EXPECT_TRUE(clean().all_positive_definite);
  EXPECT_EQ(clean().counts.gated, 0);
  EXPECT_EQ(clean().counts.screened, 0);
  EXPECT_EQ(clean().counts.rejected, 0);
}

TEST_P(BadStream, NanValuesAreRejectedAndCounted) {
  const EstimatorRun bad =
      run_with(at_bad_steps([](Eigen::Vector2d& g) { g.x() = kNan; }, [](double& r) { r = kNan; }));
  EXPECT_EQ(bad.counts.rejected, injected_gps() + (GetParam().estimator == "raw gps" ? 0 : injected_rssi()));
  expect_recovered(bad);
}

TEST_P(BadStream, InfValuesAreRejectedAndCounted) {
  const EstimatorRun bad =
      run_with(at_bad_steps([](Eigen::Vector2d& g) { g.y() = -kInf; }, [](double& r) { r = kInf; }));
  EXPECT_EQ(bad.counts.rejected, injected_gps() + (GetParam().estimator == "raw gps" ? 0 : injected_rssi()));
  expect_recovered(bad);
}

TEST_P(BadStream, GpsJumpOfKilometresIsGated) {
  if (!uses_gps())
    GTEST_SKIP() << "no GPS in this mode";
  const EstimatorRun bad = run_with(at_bad_steps([](Eigen::Vector2d& g) { g += kJump_m; }, {}));
  EXPECT_GE(bad.counts.gated, injected_gps());
  EXPECT_EQ(bad.counts.recoveries, 0);
  expect_recovered(bad);
}

TEST_P(BadStream, RssiOutliersOfFiftyDecibelsAreGated) {
  if (!uses_rssi())
    GTEST_SKIP() << "no RSSI in this mode";
  int sign = 1;
  const EstimatorRun bad = run_with(at_bad_steps({}, [sign](double& r) mutable {
    r += 50.0 * sign;
    sign = -sign;
  }));
  // The screen (rssi_screen.hpp) drops each, in every mode; what it leaves, the gate would catch beside a
  // fix.
  EXPECT_EQ(bad.counts.screened, injected_rssi());
  expect_recovered(bad);
}

TEST_P(BadStream, LastingGpsOffsetIsFollowedAfterTheRecoveryCount) {
  if (!uses_gps())
    GTEST_SKIP() << "no GPS in this mode";
  const std::size_t from = kBadSteps.front();
  const EstimatorRun bad = run_with([from](Observations& o) {
    for (std::size_t k = from; k < o.size(); ++k)
      if (o[k].gps_m)
        *o[k].gps_m += kJump_m;
  });
  EXPECT_TRUE(bad.all_finite);
  EXPECT_TRUE(bad.all_positive_definite);
  EXPECT_GE(bad.counts.gated, 5);  // the gate's (and raw GPS's) recovery count
  // Followed: at the end the estimate is near the offset track, 5 km from the truth.
  EXPECT_NEAR(bad.error_m.back(), kJump_m.norm(), 10.0);
}

const std::vector<Case> kCases = {
    {"mpcm-ukf paper", MeasurementMode::kGps},
    {"mpcm-ukf paper", MeasurementMode::kRssi},
    {"mpcm-ukf paper", MeasurementMode::kFused},
    {"mpcm-ukf moment-matched", MeasurementMode::kFused},
    {"imm", MeasurementMode::kGps},
    {"imm", MeasurementMode::kRssi},
    {"imm", MeasurementMode::kFused},
    {"particle filter", MeasurementMode::kGps},
    {"particle filter", MeasurementMode::kFused},
    {"raw gps", MeasurementMode::kGps},
};
INSTANTIATE_TEST_SUITE_P(Estimators, BadStream, testing::ValuesIn(kCases), case_name);

// A 10-minute gap (600 steps without GPS or RSSI) in a 12-minute flight, then measurements again.
constexpr std::size_t kGapFrom = 60, kGapSteps = 600;
const Flight& long_flight() {
  static const Flight f = make_flight(11, 720.0);
  return f;
}
void remove_gap(Observations& o) {
  for (std::size_t k = kGapFrom; k < kGapFrom + kGapSteps; ++k)
    o[k].gps_m.reset(), o[k].rssi_dbm.reset();
}

class LongGap : public testing::TestWithParam<Case> {};

TEST_P(LongGap, StaysSoundAndReconverges) {
  const EstimatorRun bad = run_estimator(long_flight(), GetParam().estimator, GetParam().mode, remove_gap);
  EXPECT_TRUE(bad.all_finite);
  EXPECT_TRUE(bad.all_positive_definite);
  EXPECT_GE(bad.counts.predict_only, static_cast<long>(kGapSteps));
  const EstimatorRun clean = run_estimator(long_flight(), GetParam().estimator, GetParam().mode);
  const std::size_t end = bad.error_m.size(), settled = kGapFrom + kGapSteps + 20;
  EXPECT_LE(bad.mean_error_m(settled, end), 1.0 + 1.5 * clean.mean_error_m(settled, end));
}

INSTANTIATE_TEST_SUITE_P(Estimators, LongGap,
                         testing::Values(Case{"mpcm-ukf paper", MeasurementMode::kGps},
                                         Case{"mpcm-ukf moment-matched", MeasurementMode::kFused},
                                         Case{"imm", MeasurementMode::kGps},
                                         Case{"imm", MeasurementMode::kFused},
                                         Case{"particle filter", MeasurementMode::kGps},
                                         Case{"particle filter", MeasurementMode::kFused},
                                         Case{"raw gps", MeasurementMode::kGps}),
                         case_name);

}  // namespace
}  // namespace acda::hardening

// The paper's Table I on our defaults: mean distance error of the remote UAV's estimate over >= 100 seeded
// 45-step realisations, per estimator and measurement mode. Expected ordering (Table I):
// fusion < GPS-only MPCM-UKF < raw GPS < RSSI-only.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <boost/random/normal_distribution.hpp>

#include "acda/estimation/imm_estimator.hpp"
#include "acda/estimation/local_filter.hpp"
#include "acda/estimation/raw_gps.hpp"
#include "acda/estimation/switching_estimator.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/unscented.hpp"
#include "two_uav_data.hpp"

namespace acda::estimation {
namespace {

constexpr int kRealisations = 100;

struct Moments {
  double sum = 0.0, sum_squares = 0.0, worst = 0.0;
  int count = 0;
  void add(double x) {
    sum += x;
    sum_squares += x * x;
    worst = std::max(worst, x);
    ++count;
  }
  double mean() const { return sum / count; }
  double standard_error() const { return std::sqrt((sum_squares / count - mean() * mean()) / (count - 1)); }
};

std::vector<model::UavState> local_track(const testing::TwoUavData& data, bool with_gps) {
  LocalUavFilter filter;
  filter.initialize(data.local_truth[0], Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal());
  std::vector<model::UavState> track{filter.state()};
  for (int k = 1; k < data.steps(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    filter.step(data.local_maneuvers[kk - 1], with_gps ? data.local_gps[kk] : std::nullopt);
    track.push_back(filter.state());
  }
  return track;
}

double mean_distance_error(const std::vector<model::UavState>& track, const testing::TwoUavData& data) {
  double sum = 0.0;
  for (int k = 1; k < data.steps(); ++k)
    sum += (track[static_cast<std::size_t>(k)].head<2>() -
            data.remote_truth[static_cast<std::size_t>(k)].head<2>())
               .norm();
  return sum / (data.steps() - 1);
}

/// The mean error over the mean true separation of the two UAVs over steps 1..K-1: 1 means the estimate is
/// no better than guessing the remote UAV at the local one (our definition of diverged).
double relative_error(const std::vector<model::UavState>& track, const testing::TwoUavData& data) {
  double separation = 0.0;
  for (int k = 1; k < data.steps(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    separation += (data.remote_truth[kk] - data.local_truth[kk]).head<2>().norm() / (data.steps() - 1);
  }
  const double ratio = mean_distance_error(track, data) / separation;
  return std::isfinite(ratio) ? ratio : INFINITY;
}

struct Table {
  std::map<std::string, Moments> errors, relative;
};

/// Every estimator on the same 100 realisations; prints the table.
const Table& table_one() {
  static const Table table = [] {
    Table t;
    auto& errors = t.errors;
    auto& relative = t.relative;
    SwitchingEstimatorOptions paper;  // eq. (24) and prior weights, as printed
    paper.covariance_mixing = CovarianceMixing::kPaper;
    paper.branch_weighting = BranchWeighting::kPrior;
    paper.rssi = testing::default_rssi_model();
    SwitchingEstimatorOptions matched = paper;
    matched.covariance_mixing = CovarianceMixing::kMomentMatched;
    SwitchingEstimatorOptions posterior = matched;
    posterior.branch_weighting = BranchWeighting::kPosterior;
    ImmOptions imm_options;
    imm_options.rssi = paper.rssi;
    RandomSwitchingEstimator mpcm(paper), mpcm_matched(matched), mpcm_posterior(posterior);
    SwitchingEstimatorOptions monte_carlo = posterior, unscented = posterior;
    monte_carlo.backend = std::make_shared<uq::MonteCarloBackend>(uq::MonteCarloOptions{100, 1});
    unscented.backend = std::make_shared<uq::UnscentedBackend>();
    RandomSwitchingEstimator mpcm_monte_carlo(monte_carlo), mpcm_unscented(unscented);
    ImmEstimator imm(imm_options);
    RawGpsReference raw;
    const Eigen::Matrix3d initial_covariance = Eigen::Vector3d(1.0, 1.0, 0.01).asDiagonal();
    for (int seed = 1; seed <= kRealisations; ++seed) {
      const testing::TwoUavData data = testing::make_two_uav_data(static_cast<std::uint64_t>(seed));
      Rng rng = make_stream(static_cast<std::uint64_t>(seed), 100);
      boost::random::normal_distribution<double> normal;
      model::UavState initial = data.remote_truth[0];
      // drawn in a fixed order: the last component first, as GCC evaluated these constructor arguments
      // (their order is unspecified, and clang evaluates the first first)
      const double heading = 0.1 * normal(rng);
      const double y = normal(rng);
      const double x = normal(rng);
      initial += Eigen::Vector3d(x, y, heading);
      for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kRssi, MeasurementMode::kFused}) {
        const std::vector<model::UavState> local = local_track(data, mode != MeasurementMode::kRssi);
        double local_error = 0.0;
        for (int k = 1; k < data.steps(); ++k)
          local_error += (local[static_cast<std::size_t>(k)] - data.local_truth[static_cast<std::size_t>(k)])
                             .head<2>()
                             .norm() /
                         (data.steps() - 1);
        if (mode != MeasurementMode::kFused)
          errors["local ukf (own maneuver) / " +
                 std::string(mode == MeasurementMode::kRssi ? "no gps" : "gps")]
              .add(local_error);
        const auto observations = testing::remote_observations(data, local);
        for (RemoteEstimator* estimator : std::initializer_list<RemoteEstimator*>{
                 &mpcm, &mpcm_matched, &mpcm_posterior, &mpcm_monte_carlo, &mpcm_unscented, &imm}) {
          const auto track = estimate_track(*estimator, initial, initial_covariance, observations, mode);
          errors[estimator->name() + " / " + to_string(mode)].add(mean_distance_error(track, data));
          relative[estimator->name() + " / " + to_string(mode)].add(relative_error(track, data));
        }
        if (mode == MeasurementMode::kGps)
          errors["raw gps"].add(mean_distance_error(
              estimate_track(raw, initial, initial_covariance, observations, mode), data));
      }
    }
    for (const auto& [name, m] : errors)
      std::printf("%-80s mean %.3f m  se %.3f  worst realisation %.2f m\n", name.c_str(), m.mean(),
                  m.standard_error(), m.worst);
    for (const auto& [name, m] : relative)
      std::printf("%-80s worst mean error / mean separation %.3f\n", name.c_str(), m.worst);
    return t;
  }();
  return table;
}

void expect_table_one_ordering(const std::string& estimator) {
  const Table& t = table_one();
  const double fused = t.errors.at(estimator + " / fused").mean();
  const double gps = t.errors.at(estimator + " / gps").mean();
  const double rssi = t.errors.at(estimator + " / rssi").mean();
  const double raw_gps = t.errors.at("raw gps").mean();
  EXPECT_LT(fused, gps);
  EXPECT_LT(gps, raw_gps);
  EXPECT_LT(raw_gps, rssi);
}

// Diverged: a realisation whose mean error exceeds the mean separation of the UAVs. Asserted for the MPCM
// point sets with moment-matched covariances; RSSI-only, the paper's eq. (24) form (1.72), the IMM (2.29) and
// the 100-point Monte Carlo set (1.13) do diverge on some realisations (printed above, reported in issue 4).
TEST(TableOne, NoMomentMatchedMpcmEstimatorDiverges) {
  for (const auto& [name, m] : table_one().relative) {
    if (name.rfind("mpcm-ukf (mpcm 3 per input, moment-matched", 0) == 0) {
      EXPECT_LT(m.worst, 1.0) << name;
    }
  }
}

// Moment-matched covariances (papers/liu2020/README.md) and posterior branch weights: Table I's ordering
// holds.
TEST(TableOne, OrderingHoldsForTheMomentMatchedPosteriorMpcmUkf) {
  expect_table_one_ordering("mpcm-ukf (mpcm 3 per input, moment-matched, posterior weights)");
}

// A finding, asserted so that a change which alters it is noticed: the paper's own form (eq. 24 mixes only
// the branch covariances, prior weights) is worse than raw GPS on our defaults (2.41 m against 1.24 m over
// 100 realisations), and the moment-matched mixture of papers/liu2020/README.md repairs it.
TEST(TableOne, ThePaperEq24FormLosesToRawGpsAndMomentMatchingRepairsIt) {
  const Table& t = table_one();
  const double paper = t.errors.at("mpcm-ukf (mpcm 3 per input, paper, prior weights) / gps").mean();
  const double matched =
      t.errors.at("mpcm-ukf (mpcm 3 per input, moment-matched, prior weights) / gps").mean();
  const double raw_gps = t.errors.at("raw gps").mean();
  EXPECT_GT(paper, raw_gps);
  EXPECT_LT(matched, paper);
}

}  // namespace
}  // namespace acda::estimation

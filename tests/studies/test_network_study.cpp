// The swarm's study: bit-identical across jobs; tracking beats GPS alignment and the oracle beats tracking
// over paired realisations (Student-t intervals of the paired differences); a user's predictor runs in the
// study and is handed no truth; bad specs refused.
#include "acda/studies/network_study.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "../support/rejected_field.hpp"
#include "acda/sim/learned_network_predictor.hpp"
#include "acda/sim/paired_verdict.hpp"

namespace acda::studies {
namespace {

using namespace acda::sim;
using testing_support::rejected_field;

TEST(NetworkStudy, TheStudyIsTheSameBitForBitWhateverTheJobs) {
  NetworkScenario scenario;
  scenario.uav_count = 5;
  scenario.antennas_per_uav = 2;
  NetworkStudySpec spec;
  spec.realizations = 4;
  spec.jobs = 1;
  const NetworkStudyResult one = run_network_study(scenario, spec);
  spec.jobs = 2;
  const NetworkStudyResult two = run_network_study(scenario, spec);
  for (std::size_t p = 0; p < one.predictors.size(); ++p) {
    for (std::size_t r = 0; r < one.seeds.size(); ++r) {
      EXPECT_EQ(one.metrics[p][r].pair_mean_rssi_dbm, two.metrics[p][r].pair_mean_rssi_dbm);
      EXPECT_EQ(one.metrics[p][r].connected_fraction, two.metrics[p][r].connected_fraction);
      EXPECT_EQ(one.metrics[p][r].served_fraction, two.metrics[p][r].served_fraction);
    }
    EXPECT_EQ(one.first_realizations[p].rssi_true_dbm, two.first_realizations[p].rssi_true_dbm);
  }
}

std::vector<double> mean_rssi(const std::vector<NetworkMetrics>& metrics) {
  std::vector<double> values;
  for (const NetworkMetrics& m : metrics)
    values.push_back(m.mean_rssi_dbm);
  return values;
}

TEST(NetworkStudy, TrackingBeatsGpsAlignmentAndTheOracleBeatsTracking) {
  NetworkStudySpec spec;
  spec.predictors = {"tracking", "gps-alignment", "oracle"};
  spec.realizations = 12;
  spec.jobs = 2;
  const NetworkStudyResult result = run_network_study(NetworkScenario{}, spec);
  const PairedVerdict over_gps =
      judge_paired(mean_rssi(result.metrics[0]), mean_rssi(result.metrics[1]), ClaimDirection::kFirstLarger);
  EXPECT_EQ(over_gps.verdict, Verdict::kHolds) << over_gps.mean_difference << " dB";
  const PairedVerdict under_oracle =
      judge_paired(mean_rssi(result.metrics[2]), mean_rssi(result.metrics[0]), ClaimDirection::kFirstLarger);
  EXPECT_EQ(under_oracle.verdict, Verdict::kHolds) << under_oracle.mean_difference << " dB";
}

TEST(NetworkStudy, TwoUavsIn3dTheLearnedPredictorBeatsGpsAlignmentAndTracking) {
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  NetworkStudySpec spec;
  spec.predictors = {"learned", "gps-alignment", "tracking"};
  spec.realizations = 80;
  spec.jobs = 2;
  const NetworkStudyResult result = run_network_study(scenario, spec);
  for (std::size_t other : {1u, 2u}) {
    const PairedVerdict verdict = judge_paired(mean_rssi(result.metrics[0]), mean_rssi(result.metrics[other]),
                                               ClaimDirection::kFirstLarger);
    EXPECT_EQ(verdict.verdict, Verdict::kHolds)
        << result.predictors[other] << ": " << verdict.mean_difference;
  }
}

TEST(NetworkStudy, WithGpsDeniedTheParticleFiltersRssiBeatsPredictingOnThePdfsAlone) {
  // Every GPS denied from 10 to 30 s: the MPCM-UKF predicts on the pdfs alone through the gap, the
  // particle filter weighs the RSSI from each neighbour and the aim it sends, its antenna lobing (measured
  // on these seeds: +1.49 dB, interval 1.00 to 1.99).
  NetworkScenario scenario;
  scenario.gps.horizontal.denied_windows = {{10.0, 30.0}};
  NetworkStudySpec spec;
  spec.predictors = {"learned-pf", "learned"};
  spec.realizations = 20;
  spec.jobs = 2;
  const NetworkStudyResult result = run_network_study(scenario, spec);
  const PairedVerdict verdict =
      judge_paired(mean_rssi(result.metrics[0]), mean_rssi(result.metrics[1]), ClaimDirection::kFirstLarger);
  EXPECT_EQ(verdict.verdict, Verdict::kHolds) << verdict.mean_difference << " dB";
}

TEST(NetworkStudy, WithEveryFixTheParticleFiltersPointAsTheMpcmUkfDoes) {
  // With a fix on every step the particle filters weigh no RSSI, and their one-step predictions are as
  // good as the MPCM-UKF's: the paired difference of the mean RSSI is within 0.1 dB (measured on seeds
  // 1001-1100, 2 UAVs: +0.009 dB, interval 0.005 to 0.013; on these 20, +0.013).
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  NetworkStudySpec spec;
  spec.predictors = {"tracking-pf", "tracking"};
  spec.realizations = 20;
  spec.jobs = 2;
  const NetworkStudyResult result = run_network_study(scenario, spec);
  const PairedVerdict verdict =
      judge_paired(mean_rssi(result.metrics[0]), mean_rssi(result.metrics[1]), ClaimDirection::kFirstLarger);
  EXPECT_LT(std::abs(verdict.mean_difference), 0.1);
  EXPECT_LT(verdict.interval_high - verdict.interval_low, 0.2);
}

TEST(NetworkStudy, In3dTableIIsRssiOnlyPredictorKeepsTheNeighbourInItsBeamButLosesToFusion) {
  // Table II's rows in 3-D (two UAVs, one antenna each): learned-rssi, on the RSSI and the aims sent after
  // 15 s, stays within 2 dB of GPS alignment (measured over seeds 1-100: -0.62 dB, interval -0.94 to -0.29;
  // over these 40 -0.57, -1.04 to -0.09), and fusion with the fixes beats it (over these 40: +1.35 dB,
  // interval 0.92 to 1.78).
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  NetworkStudySpec spec;
  spec.predictors = {"learned-rssi", "learned", "gps-alignment"};
  spec.realizations = 40;
  spec.jobs = 2;
  const NetworkStudyResult result = run_network_study(scenario, spec);
  const PairedVerdict fusion =
      judge_paired(mean_rssi(result.metrics[1]), mean_rssi(result.metrics[0]), ClaimDirection::kFirstLarger);
  EXPECT_EQ(fusion.verdict, Verdict::kHolds) << fusion.mean_difference << " dB";
  const PairedVerdict alignment =
      judge_paired(mean_rssi(result.metrics[0]), mean_rssi(result.metrics[2]), ClaimDirection::kFirstLarger);
  EXPECT_GT(alignment.interval_low, -2.0) << alignment.mean_difference << " dB";
}

TEST(NetworkStudy, LearningBringsEachAntennasShiftNearerTheTruth) {
  // 300-s flights of the default swarm: at the end, the learned shifts' mean squared error over every
  // antenna of 10 realisations (120 antennas) against the truth's own mean square (the error of not
  // learning): learning removes more than half of it (measured: 62 %, most of it in azimuth, whose prior
  // spread is three times the elevation's).
  NetworkScenario scenario;
  scenario.duration_s = 300.0;
  double learned = 0.0, unlearned = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::vector<const LearnedNetworkPredictor*> predictors;
    NetworkSimulation simulation(scenario, seed, [&] {
      auto predictor = std::make_unique<LearnedNetworkPredictor>();
      predictors.push_back(predictor.get());
      return predictor;
    });
    while (!simulation.done())
      simulation.step();
    for (int u = 0; u < scenario.uav_count; ++u)
      for (int a = 0; a < scenario.antennas_per_uav; ++a) {
        const model::PanTiltAntenna& truth = simulation.antennas()[u * scenario.antennas_per_uav + a];
        const model::Pointing shift = predictors[u]->shift_filters()[a].shift();
        learned += std::pow(shift.azimuth_rad - truth.azimuth_shift_rad, 2) +
                   std::pow(shift.elevation_rad - truth.elevation_shift_rad, 2);
        unlearned += std::pow(truth.azimuth_shift_rad, 2) + std::pow(truth.elevation_shift_rad, 2);
      }
  }
  EXPECT_LT(learned, 0.5 * unlearned) << learned << " against " << unlearned;
}

TEST(NetworkStudy, TheBatchFitLearnsEachAntennasWholeEnvironment) {
  // learned-fit's Ceres fit of (G_max, G_min, d_az, d_el) over 120-s flights of two UAVs, 20 seeds (40
  // antennas): at the end, its shifts' summed squared error against the truth's own (the error of not
  // learning), which it more than halves; and the errors' Mahalanobis norm under the fits' shift
  // covariances, chi-square with 2 degrees of freedom where the covariance is right: its mean over 40
  // within 4 standard errors of 2, 4 sqrt(4 / 40). Printed beside them, the shift filter's error on the
  // same samples and the fit's G_max error.
  NetworkScenario scenario;
  scenario.uav_count = 2;
  scenario.antennas_per_uav = 1;
  scenario.duration_s = 120.0;
  double fitted = 0.0, filtered = 0.0, unlearned = 0.0, gain_error = 0.0, mahalanobis = 0.0;
  int antennas = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::vector<const LearnedNetworkPredictor*> predictors;
    NetworkSimulation simulation(scenario, seed, [&] {
      auto predictor = std::make_unique<LearnedNetworkPredictor>(ShiftProbing{}, NeighbourTracking{},
                                                                 EnvironmentBatchFit{"ceres"});
      predictors.push_back(predictor.get());
      return predictor;
    });
    while (!simulation.done())
      simulation.step();
    for (int u = 0; u < scenario.uav_count; ++u) {
      const model::PanTiltAntenna& truth = simulation.antennas()[u];
      const std::optional<learning::PanTiltFit>& fit = predictors[u]->batch_fits()[0];
      ASSERT_TRUE(fit && fit->covariance) << "seed " << seed;
      const Eigen::Vector2d error(fit->parameters.azimuth_shift_rad - truth.azimuth_shift_rad,
                                  fit->parameters.elevation_shift_rad - truth.elevation_shift_rad);
      const model::Pointing filter = predictors[u]->shift_filters()[0].shift();
      fitted += error.squaredNorm();
      filtered += std::pow(filter.azimuth_rad - truth.azimuth_shift_rad, 2) +
                  std::pow(filter.elevation_rad - truth.elevation_shift_rad, 2);
      unlearned += std::pow(truth.azimuth_shift_rad, 2) + std::pow(truth.elevation_shift_rad, 2);
      gain_error += std::pow(fit->parameters.gain_max_dbi - truth.pattern.gain_max_dbi, 2);
      mahalanobis += error.dot(Eigen::Matrix2d(fit->covariance->bottomRightCorner<2, 2>()).inverse() * error);
      ++antennas;
    }
  }
  std::printf(
      "shifts' squared error: fit %.4f, filter %.4f, unlearned %.4f rad^2; G_max rms %.3f dB; "
      "Mahalanobis %.2f\n",
      fitted, filtered, unlearned, std::sqrt(gain_error / antennas), mahalanobis / antennas);
  EXPECT_LT(fitted, 0.5 * unlearned);
  EXPECT_NEAR(mahalanobis / antennas, 2.0, 4.0 * std::sqrt(4.0 / antennas));
}

/// A user's predictor: every UAV where the formation started; counts the truth it was handed.
class StartingPointPredictor final : public NetworkPredictor {
 public:
  static inline int truths_handed = 0;
  std::string name() const override { return "starting-point"; }
  void reset(const NetworkScenario&, int, std::span<const model::UavState3d> initial) override {
    start_.clear();
    for (const model::UavState3d& state : initial)
      start_.push_back(model::position_of(state));
  }
  void predict(const NetworkObservation&, const NetworkTruth* truth, NetworkPrediction& prediction) override {
    truths_handed += truth != nullptr ? 1 : 0;
    prediction.positions = start_;
  }

 private:
  std::vector<Eigen::Vector3d> start_;
};

TEST(NetworkStudy, AUsersPredictorRunsInTheStudyAndIsHandedNoTruth) {
  if (!network_predictor_registry().contains("starting-point"))
    network_predictor_registry().add("starting-point", "a test's",
                                     [] { return std::make_unique<StartingPointPredictor>(); });
  NetworkStudySpec spec;
  spec.predictors = {"starting-point", "gps-alignment"};
  spec.realizations = 3;
  const NetworkStudyResult result = run_network_study(NetworkScenario{}, spec);
  EXPECT_EQ(StartingPointPredictor::truths_handed, 0);
  // Pointing where the swarm was loses to pointing where it is, on every seed.
  for (std::size_t r = 0; r < 3; ++r)
    EXPECT_LT(result.metrics[0][r].mean_rssi_dbm, result.metrics[1][r].mean_rssi_dbm) << r;
}

TEST(NetworkStudy, BelievingTheTruePdfsChangesNothingAndOtherPdfsOnlyTheFilters) {
  NetworkScenario scenario;
  NetworkStudySpec spec;
  spec.predictors = {"tracking", "learned", "gps-alignment", "oracle"};
  spec.realizations = 3;
  const NetworkStudyResult plain = run_network_study(scenario, spec);
  NetworkScenario believing_truth = scenario;
  believing_truth.believed_mobility = scenario.mobility;
  believing_truth.believed_vertical = scenario.vertical;
  const NetworkStudyResult same = run_network_study(believing_truth, spec);
  NetworkScenario wrong = scenario;
  wrong.believed_vertical = scenario.vertical;
  wrong.believed_vertical->switch_rate_per_s = 0.9;   // 0.2 flown
  wrong.believed_vertical->climb_rate_std_mps = 3.0;  // 1 flown
  const NetworkStudyResult other = run_network_study(wrong, spec);
  for (std::size_t p = 0; p < spec.predictors.size(); ++p) {
    const bool filters = p < 2;  // tracking and learned use the belief; GPS alignment and the oracle do not
    for (std::size_t r = 0; r < plain.seeds.size(); ++r) {
      EXPECT_EQ(plain.metrics[p][r].pair_mean_rssi_dbm, same.metrics[p][r].pair_mean_rssi_dbm);
      if (filters)
        EXPECT_NE(plain.metrics[p][r].mean_rssi_dbm, other.metrics[p][r].mean_rssi_dbm) << spec.predictors[p];
      else
        EXPECT_EQ(plain.metrics[p][r].mean_rssi_dbm, other.metrics[p][r].mean_rssi_dbm) << spec.predictors[p];
    }
  }
}

TEST(NetworkStudy, ThePdfsAreEstimatedOnTheSeedsAfterTheStudysOwn) {
  NetworkStudySpec spec;
  spec.first_seed = 11;
  spec.realizations = 5;
  const EstimatedPdfScenario believed = with_pdfs_estimated(NetworkScenario{}, spec, 3);
  EXPECT_EQ(believed.estimate.seeds, (std::vector<std::uint64_t>{16, 17, 18}));
  ASSERT_TRUE(believed.scenario.believed_mobility && believed.scenario.believed_vertical);
  EXPECT_EQ(believed.scenario.believed_vertical->switch_rate_per_s,
            believed.estimate.row(ClimbQuantity::kSwitchRate).estimated.mean);
  EXPECT_EQ(rejected_field([&] { with_pdfs_estimated(NetworkScenario{}, spec, 0); }),
            "network.estimated_pdf_flights");
}

TEST(NetworkStudy, BadBeliefsAreRefusedByName) {
  NetworkScenario scenario;
  scenario.believed_mobility = scenario.mobility;
  scenario.believed_mobility->speed_max_mps = scenario.believed_mobility->speed_min_mps - 1.0;
  EXPECT_EQ(rejected_field([&] { scenario.validate(); }).rfind("network.believed_mobility.", 0), 0u);
  scenario.believed_mobility = scenario.mobility;
  scenario.believed_mobility->switch_rate_per_s = 1.5;  // beyond 1 / step_s
  EXPECT_EQ(rejected_field([&] { scenario.validate(); }), "network.believed_mobility.switch_rate_per_s");
  scenario.believed_mobility.reset();
  scenario.believed_vertical = scenario.vertical;
  scenario.believed_vertical->climb_rate_std_mps = -1.0;
  EXPECT_EQ(rejected_field([&] { scenario.validate(); }), "network.believed_vertical.climb_rate_std_mps");
}

TEST(NetworkStudy, BadSpecsAreRefused) {
  NetworkStudySpec spec;
  spec.predictors = {"oracle", "oracle"};
  EXPECT_EQ(rejected_field([&] { spec.validate(); }), "network.predictors");
  spec.predictors = {"no-such"};
  EXPECT_EQ(rejected_field([&] { spec.validate(); }), "network.predictors");
  spec.predictors = {};
  EXPECT_EQ(rejected_field([&] { spec.validate(); }), "network.predictors");
  spec.predictors = {"oracle"};
  spec.realizations = 0;
  EXPECT_EQ(rejected_field([&] { spec.validate(); }), "network.realizations");
  spec.realizations = 1;
  spec.jobs = -1;
  EXPECT_EQ(rejected_field([&] { spec.validate(); }), "network.jobs");
}

}  // namespace
}  // namespace acda::studies

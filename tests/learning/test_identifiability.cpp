// What the RSSI data can identify, measured: the Fisher information of (G_max, G_min, theta_env) under the
// paper's assumptions (both antennas of one type, the remote at its optimum) for several pointing patterns,
// and whether the mirror shift -theta_env can explain the same data. The table is printed for the report.
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/QR>

#include "acda/learning/identifiability.hpp"
#include "acda/learning/synthetic_samples.hpp"

namespace acda::learning {
namespace {

const EnvironmentParameters kTruth{11.0, -8.0, 0.25};
constexpr double kNoiseDb = 2.0;
constexpr int kSamples = 20;

std::vector<RssiSample> pointing(double aim_offset_rad, double sweep_amplitude_rad) {
  SyntheticLinkOptions link = same_type_link(kTruth);
  link.aim_offset_rad = aim_offset_rad;
  link.sweep_amplitude_rad = sweep_amplitude_rad;
  Rng rng = make_stream(0, 0);
  return synthetic_samples(link, kSamples, rng);  // noise-free
}

/// The RMS residual (dB) of the best fit with the shift fixed at `shift_rad`: for a fixed shift the model is
/// linear in (G_max, G_min), so the best gains come from linear least squares.
double profile_rms_db(const RssiModel& model, double shift_rad, const std::vector<RssiSample>& samples) {
  Eigen::MatrixXd design(samples.size(), 2);
  Eigen::VectorXd target(samples.size());
  const EnvironmentParameters zero_gains{0.0, 0.0, shift_rad};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    Eigen::RowVector3d row;
    target[k] = samples[k].rssi_dbm - model.predict_rssi_dbm(zero_gains, samples[k], row);
    design.row(k) = row.head<2>();
  }
  const Eigen::Vector2d gains = design.completeOrthogonalDecomposition().solve(target);
  return std::sqrt((design * gains - target).squaredNorm() / samples.size());
}

TEST(Identifiability, SteadyAtTheOptimumIdentifiesOnlyGainMax) {
  const RssiModel model = rssi_model_of(same_type_link(kTruth), RemoteAntennaModel::same_type);
  const auto samples = pointing(kTruth.environment_shift_rad, 0.0);
  const Identifiability information = assess_identifiability(model, kTruth, samples, kNoiseDb);
  EXPECT_EQ(information.rank, 1);
  EXPECT_NEAR(information.fisher_information(1, 1), 0.0, 1e-12);  // dz/dG_min = 2 - 2 AF = 0
  EXPECT_NEAR(information.fisher_information(2, 2), 0.0, 1e-12);  // dz/dtheta_env = span AF'(0) = 0
  EXPECT_NEAR(information.fisher_information(0, 0), kSamples * 4.0 / (kNoiseDb * kNoiseDb), 1e-9);
}

TEST(Identifiability, SteadyAtTheLineOfSightCannotTellTheShiftsSign) {
  const RssiModel model = rssi_model_of(same_type_link(kTruth), RemoteAntennaModel::same_type);
  const auto samples = pointing(0.0, 0.0);  // GPS alignment
  EXPECT_EQ(assess_identifiability(model, kTruth, samples, kNoiseDb).rank, 1);
  EnvironmentParameters mirror = kTruth;
  mirror.environment_shift_rad = -kTruth.environment_shift_rad;
  for (const RssiSample& sample : samples)
    EXPECT_NEAR(model.predict_rssi_dbm(mirror, sample), sample.rssi_dbm, 1e-9);
}

TEST(Identifiability, SweepingTheBeamIdentifiesAllThree) {
  const RssiModel same_type = rssi_model_of(same_type_link(kTruth), RemoteAntennaModel::same_type);
  const RssiModel known_remote = rssi_model_of(same_type_link(kTruth), RemoteAntennaModel::known_pattern);
  std::printf("%-34s %4s %10s %9s %9s %9s %11s\n", "pointing (20 samples, 2 dB noise)", "rank", "1/cond",
              "sd G_max", "sd G_min", "sd theta", "mirror rms");
  double previous_shift_sd = INFINITY;
  for (const double sweep : {0.0, 0.02, 0.05, 0.1, 0.2, 0.5, 0.8}) {
    for (const double aim : {kTruth.environment_shift_rad, 0.0}) {
      const auto samples = pointing(aim, sweep);
      const Identifiability information = assess_identifiability(same_type, kTruth, samples, kNoiseDb);
      const double mirror = profile_rms_db(same_type, -kTruth.environment_shift_rad, samples);
      char label[64];
      std::snprintf(label, sizeof label, "%s +- %.2f rad", aim == 0.0 ? "line of sight" : "optimum", sweep);
      std::printf("%-34s %4d %10.2e %9.3g %9.3g %9.3g %11.3g\n", label, information.rank,
                  information.reciprocal_condition, information.standard_deviation_bound[0],
                  information.standard_deviation_bound[1], information.standard_deviation_bound[2], mirror);
      if (aim != 0.0 && sweep > 0.0) {
        EXPECT_EQ(information.rank, 3) << label;
        EXPECT_LT(information.standard_deviation_bound[2], previous_shift_sd) << label;
        previous_shift_sd = information.standard_deviation_bound[2];
        EXPECT_GT(mirror, 0.0) << label;
      }
    }
  }
  // At a sweep of +-0.5 rad about the optimum theta_env is known to a few hundredths of a radian and the
  // mirror shift is rejected: its misfit, N rms^2 / sigma^2, exceeds chi-square(1)'s 99 % point (6.63).
  // G_min stays poor (sd ~ 6 dB): it shows only far off the beam axis. A known remote pattern quarters the
  // information on G_max (one antenna carries it, not two: the sd doubles) and changes little else.
  const auto swept = pointing(kTruth.environment_shift_rad, 0.5);
  const Identifiability paper = assess_identifiability(same_type, kTruth, swept, kNoiseDb);
  const Identifiability known = assess_identifiability(known_remote, kTruth, swept, kNoiseDb);
  EXPECT_LT(paper.standard_deviation_bound[2], 0.05);
  const double mirror_rms = profile_rms_db(same_type, -kTruth.environment_shift_rad, swept);
  EXPECT_GT(kSamples * mirror_rms * mirror_rms / (kNoiseDb * kNoiseDb), 6.63);
  EXPECT_GT(paper.standard_deviation_bound[1], 2.0);
  EXPECT_NEAR(known.standard_deviation_bound[0], 2.0 * paper.standard_deviation_bound[0], 0.05);
  std::printf("sweep +-0.5 rad about the optimum, sd of (G_max, G_min, theta_env):\n");
  std::printf("  same_type     %.3g %.3g %.3g\n  known_pattern %.3g %.3g %.3g\n",
              paper.standard_deviation_bound[0], paper.standard_deviation_bound[1],
              paper.standard_deviation_bound[2], known.standard_deviation_bound[0],
              known.standard_deviation_bound[1], known.standard_deviation_bound[2]);
}

}  // namespace
}  // namespace acda::learning

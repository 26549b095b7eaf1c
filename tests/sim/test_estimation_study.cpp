// The estimation study (Table I) on our defaults over 100 realisations: the ordering of Table I for the
// working MPCM-UKF, no RSSI-only divergence, the particle filter at or below the MPCM-UKF; deterministic
// per seed; options validated by name.
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/rejected_field.hpp"
#include "acda/error.hpp"
#include "acda/sim/estimation_study.hpp"

namespace acda::sim {
namespace {

using estimation::MeasurementMode;

constexpr const char* kWorking = "mpcm-ukf moment-matched";

EstimationStudyOptions test_options() {
  EstimationStudyOptions options;
  options.realizations = 100;
  options.particle_count = 5000;  // modest, for the suite's time; the ceiling is near 10000 (bench)
  return options;
}

/// One study, shared by the tests below.
const EstimationStudyResult& study() {
  static const EstimationStudyResult result = [] {
    EstimationStudyResult r = run_estimation_study(Scenario{}, test_options());
    std::printf("%s", r.report().c_str());
    return r;
  }();
  return result;
}

double mean_error(const std::string& estimator, MeasurementMode mode) {
  return study().row({estimator, mode}).error_m.mean;
}

TEST(EstimationStudy, TableOneOrderingHoldsForTheWorkingMpcmUkf) {
  const double fused = mean_error(kWorking, MeasurementMode::kFused);
  const double gps = mean_error(kWorking, MeasurementMode::kGps);
  const double raw = mean_error("raw gps", MeasurementMode::kGps);
  const double rssi = mean_error(kWorking, MeasurementMode::kRssi);
  EXPECT_LT(fused, gps);
  EXPECT_LT(gps, raw);
  EXPECT_LT(raw, rssi);
}

// Diverged: a realisation whose mean error reaches the mean separation of the UAVs (as test_table1.cpp).
TEST(EstimationStudy, NoRssiOnlyRealisationDivergesForTheWorkingMpcmUkf) {
  const EstimationRow& row = study().row({kWorking, MeasurementMode::kRssi});
  EXPECT_EQ(row.diverged_realizations, 0);
  EXPECT_LT(row.worst_relative_error, 1.0);
}

// The particle filter on the true model is the ceiling: at or below the MPCM-UKF in every mode, up to the
// standard errors of the paired difference.
TEST(EstimationStudy, ParticleFilterIsAtOrBelowTheMpcmUkf) {
  const auto& keys = estimation_rows();
  for (MeasurementMode mode : {MeasurementMode::kGps, MeasurementMode::kRssi, MeasurementMode::kFused}) {
    const auto index = [&](const std::string& estimator) {
      return static_cast<std::size_t>(std::find(keys.begin(), keys.end(), EstimationRowKey{estimator, mode}) -
                                      keys.begin());
    };
    const auto& pf = study().errors_m[index("particle filter")];
    const auto& mpcm = study().errors_m[index(kWorking)];
    std::vector<double> difference;
    for (std::size_t r = 0; r < pf.size(); ++r)
      difference.push_back(pf[r] - mpcm[r]);
    const MeanWithError paired = mean_with_error(difference);
    EXPECT_LT(paired.mean, 2.0 * paired.standard_error) << estimation::to_string(mode);
  }
}

TEST(EstimationStudy, EveryRowHasEveryRealisationAndATrace) {
  const EstimationStudyResult& result = study();
  ASSERT_EQ(result.rows.size(), estimation_rows().size());
  ASSERT_EQ(result.traced_estimates.size(), estimation_rows().size());
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    EXPECT_EQ(result.errors_m[i].size(), 100u);
    EXPECT_EQ(result.traced_estimates[i].size(), result.traced.steps.size());
    EXPECT_GT(result.rows[i].seconds_per_step, 0.0);
    EXPECT_FALSE(result.rows[i].description.empty());
  }
  EXPECT_EQ(result.traced.seed, 1u);
}

// A realisation's result depends on its seed alone: run alone, it gives the study's numbers.
TEST(EstimationStudy, ARealisationDependsOnItsSeedAlone) {
  EstimationStudyOptions options = test_options();
  const RealizationEstimates alone = run_estimation_realization(Scenario{}, options, 37, false);
  ASSERT_EQ(alone.rows.size(), estimation_rows().size());
  for (std::size_t i = 0; i < alone.rows.size(); ++i)
    EXPECT_EQ(alone.rows[i].mean_error_m, study().errors_m[i][36]) << i;
}

TEST(EstimationStudy, RejectsOptionsNamingTheField) {
  const auto field_of = [](const EstimationStudyOptions& options) {
    return testing_support::rejected_field([&] { options.validate(); });
  };
  EstimationStudyOptions options;
  options.realizations = 0;
  EXPECT_EQ(field_of(options), "estimation.realizations");
  options = {};
  options.traced_realization = 10;
  EXPECT_EQ(field_of(options), "estimation.traced_realization");
  options = {};
  options.particle_count = 0;
  EXPECT_EQ(field_of(options), "estimation.particle_count");
  options = {};
  options.particle_resample_threshold = 1.5;
  EXPECT_EQ(field_of(options), "estimation.particle_resample_threshold");
  options = {};
  options.initial_heading_std_rad = 0.0;
  EXPECT_EQ(field_of(options), "estimation.initial_heading_std_rad");
}

}  // namespace
}  // namespace acda::sim

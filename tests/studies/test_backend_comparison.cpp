// The backend comparison as a library study: a user's backend's rows beside the library's, random backends
// replicated with their spread, deterministic ones run once; the 3-D position against the 2-D one.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "acda/studies/backend_comparison.hpp"
#include "acda/uq/backend_registry.hpp"
#include "acda/uq/monte_carlo.hpp"

namespace acda::studies {
namespace {

BackendComparisonSpec small_spec() {
  BackendComparisonSpec spec;
  spec.mpcm_max_points = 3;
  spec.smolyak_max_level = 1;
  spec.sobol_max_exponent = 4;
  spec.monte_carlo_max_exponent = 2;
  return spec;
}

const uq::ComparisonRow& row_of(const MappingResult& mapping, const std::string& backend) {
  for (const uq::ComparisonRow& row : mapping.rows)
    if (row.backend == backend)
      return row;
  throw std::out_of_range("no row " + backend);
}

TEST(BackendComparison, RunsTheLibrarysSweepsThenTheSpecsOwnBackends) {
  BackendComparisonSpec spec = small_spec();
  spec.extra_backends = {{"mpcm", 7}};
  const std::vector<BackendChoice> backends = compared_backends(spec);
  ASSERT_FALSE(backends.empty());
  EXPECT_EQ(backends.front().name, "mpcm");
  EXPECT_EQ(backends.back().name, "mpcm");
  EXPECT_EQ(backends.back().size, 7);
  const std::vector<MappingResult> results = compare_backends(spec);
  ASSERT_EQ(results.size(), 6u);  // the paper's four, and the two 3-D twins
  for (const MappingResult& mapping : results) {
    const bool three_d = mapping.mapping.ends_with("-3d");
    EXPECT_EQ(mapping.inputs, three_d ? 3 : 2) << mapping.mapping;
    EXPECT_EQ(mapping.rows.size(), backends.size());
    EXPECT_EQ(mapping.rows.back().backend, three_d ? "mpcm 7x7x7" : "mpcm 7x7");
    EXPECT_EQ(mapping.rows.back().evaluations, three_d ? 343 : 49);
  }
  spec.climb_rate = "";
  EXPECT_EQ(compare_backends(spec).size(), 4u);
  // The one-step mapping is linear in the speed and smooth in the curvature: MPCM 7x7 is exact to rounding.
  EXPECT_LT(row_of(results[0], "mpcm 7x7").absolute_error, 1e-9);
}

TEST(BackendComparison, ARandomBackendIsReplicatedWithItsSpreadAndADeterministicOneRunsOnce) {
  BackendComparisonSpec spec = small_spec();
  spec.replicates = 8;
  const MappingResult one_step = compare_backends(spec)[0];
  const uq::ComparisonRow& monte_carlo = row_of(one_step, "monte-carlo 100");
  EXPECT_EQ(monte_carlo.replicates, 8);
  EXPECT_GT(monte_carlo.absolute_error_std, 0.0);
  // The error of a mean of M = 100 draws is about s / sqrt(M) per output (s: the largest output deviation);
  // |N(0, 1)| has mean 0.8, so the mean over 8 replicates of the larger of two outputs' errors lies well
  // inside (0.1, 3) s / sqrt(M).
  const double scale = one_step.largest_std / std::sqrt(100.0);
  EXPECT_GT(monte_carlo.absolute_error, 0.1 * scale);
  EXPECT_LT(monte_carlo.absolute_error, 3.0 * scale);
  const uq::ComparisonRow& mpcm = row_of(one_step, "mpcm 3x3");
  EXPECT_EQ(mpcm.replicates, 1);
  EXPECT_EQ(mpcm.absolute_error_std, 0.0);
}

TEST(BackendComparison, TheThreeDimensionalPositionIsTheTwoDimensionalOneWithAnExactAltitude) {
  // The N-step position in 3-D from the 2-D mapping's state: x and y do not depend on the climb rate, and
  // the altitude is linear in it (exact on any Gauss rule), so MPCM with n points per input has the 2-D
  // mapping's error with n x n, to rounding.
  const BackendComparisonSpec spec = small_spec();
  const std::vector<MappingResult> results = compare_backends(spec);
  const auto mapping = [&](const std::string& name) {
    for (const MappingResult& m : results)
      if (m.mapping == name)
        return m;
    throw std::out_of_range("no mapping " + name);
  };
  const MappingResult flat = mapping("n-step-position"), climbing = mapping("n-step-position-3d");
  for (int n = 1; n <= spec.mpcm_max_points; ++n) {
    const std::string size = std::to_string(n);
    const uq::ComparisonRow& two = row_of(flat, "mpcm " + size + "x" + size);
    const uq::ComparisonRow& three = row_of(climbing, "mpcm " + size + "x" + size + "x" + size);
    EXPECT_NEAR(three.absolute_error, two.absolute_error, 1e-11) << n;
    EXPECT_EQ(three.evaluations, two.evaluations * n);
  }
  EXPECT_EQ(climbing.mpcm_points_for[0], flat.mpcm_points_for[0]);
  EXPECT_EQ(climbing.mpcm_evaluations_for(0), flat.mpcm_evaluations_for(0) * flat.mpcm_points_for[0]);
  // MPCM-OFFD on three inputs: the half fraction of the two-point grid (2^(3-1) runs of resolution III).
  const auto offd = std::find_if(climbing.rows.begin(), climbing.rows.end(), [](const uq::ComparisonRow& r) {
    return r.backend.starts_with("mpcm-offd");
  });
  ASSERT_NE(offd, climbing.rows.end());
  EXPECT_EQ(offd->evaluations, 4);
}

TEST(BackendComparison, AnUnknownBackendOrAnOutOfRangeKeyIsRefusedByName) {
  BackendComparisonSpec spec = small_spec();
  spec.extra_backends = {{"latin-hypercube", 10}};
  try {
    compare_backends(spec);
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "extra_backends[0].name");
  }
  spec = small_spec();
  spec.replicates = 0;
  EXPECT_THROW(spec.validate(), InvalidArgument);
  spec = small_spec();
  spec.extra_backends = {{"mpcm", 0}};
  EXPECT_THROW(spec.validate(), InvalidArgument);
  spec = small_spec();
  spec.climb_rate = "normal:0";
  try {
    spec.validate();
    FAIL();
  } catch (const InvalidArgument& error) {
    EXPECT_EQ(error.field(), "climb_rate");
  }
}

}  // namespace
}  // namespace acda::studies

// The innovation gate on clean data (issue 7), over the realisations of the default estimation study. A
// consistent filter (its predicted spread that of its errors) given correct measurements gates none: with
// the gate at probability 1e-12 per part, P(any false gating over these runs) < 1e-8. The MPCM-UKF with the
// paper's eq. (24) mixture is not consistent (it omits the spread of the branch means) and does gate some
// correct values, those its overconfident belief cannot explain (1 fused and 3 RSSI-only over these seeds
// when written); its counts are recorded, not asserted. Every other row, RSSI-only included, gates none. The
// RSSI outlier screen needs no belief: it drops no value of any row.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "acda/sim/estimation_study.hpp"
#include "bad_streams.hpp"

namespace acda::hardening {
namespace {

bool consistent(const sim::EstimationRowKey& row) {
  return row.estimator != "mpcm-ukf paper";
}

TEST(CleanStudy, NoConsistentEstimatorGatesACorrectMeasurement) {
  const sim::EstimationStudyOptions defaults;
  const double duration_s = sim::Scenario{}.duration_s;
  std::map<std::string, long> gated_by_row;
  long consistent_runs = 0;
  for (int r = 0; r < defaults.realizations; ++r) {
    const Flight flight = make_flight(defaults.first_seed + static_cast<std::uint64_t>(r), duration_s);
    for (const sim::EstimationRowKey& row : sim::estimation_rows()) {
      if (row.estimator == sim::kLocalFilterLabel)
        continue;  // the local filter sees its own GPS only: no remote measurement to gate
      const EstimatorRun clean = run_estimator(flight, row.estimator, row.mode);
      const std::string name = row.estimator + " " + sim::mode_label(row);
      EXPECT_TRUE(clean.all_finite) << name << " seed " << r;
      EXPECT_TRUE(clean.all_positive_definite) << name << " seed " << r;
      EXPECT_EQ(clean.counts.screened, 0) << name << " seed " << r;
      gated_by_row[name] += clean.counts.gated + clean.counts.recoveries;
      if (consistent(row)) {
        ++consistent_runs;
        EXPECT_EQ(clean.counts.gated, 0) << name << " seed " << r;
        EXPECT_EQ(clean.counts.recoveries, 0) << name << " seed " << r;
      }
    }
  }
  EXPECT_GT(consistent_runs, 10 * defaults.realizations);
  for (const auto& [name, gated] : gated_by_row)
    RecordProperty(name, std::to_string(gated));
}

}  // namespace
}  // namespace acda::hardening

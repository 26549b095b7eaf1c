#pragma once
// The orderings of the paper's Tables I and II as claims on paired realisations (sim/paired_verdict.hpp):
// every estimator or controller ran on the same seeds, so each claim is judged on the per-realisation
// differences.
//   Table I (mean distance error, m; the moment-matched MPCM-UKF): fused < GPS only, GPS only < raw GPS,
//     raw GPS < RSSI only; the particle filter below the MPCM-UKF in GPS-only and in fused mode.
//   Table II: each learned controller above GPS alignment in mean RSSI (dBm) and below it in angle error
//     (rad, the mean over both UAVs); learned-fused above learned-rssi in mean RSSI; the oracle above every
//     other controller in mean RSSI.
#include <string>
#include <vector>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/paired_verdict.hpp"

namespace acda::studies {

/// One ordering of a table, judged on paired realisations.
struct OrderingVerdict {
  std::string table;           ///< "I" or "II"
  std::string claim;           ///< e.g. "fused < GPS only (moment-matched MPCM-UKF)"
  std::string metric;          ///< the metric compared, with its unit, e.g. "mean error (m)"
  sim::PairedVerdict verdict;  ///< on the differences first - second of the claim
};

/// Table I's orderings on `table1`'s realisations. Throws std::out_of_range when a row the claims name
/// (table1_estimators()' moment-matched MPCM-UKF, particle filter, raw GPS) is not in the result.
std::vector<OrderingVerdict> table1_verdicts(const sim::EstimationStudyResult& table1);

/// Table II's orderings on `table2`'s realisations: for every arm whose name starts with "learned", for
/// learned-fused against learned-rssi when both are present, and for the arm "oracle" when present. Throws
/// std::out_of_range when a learned arm is present without an arm "gps-alignment".
std::vector<OrderingVerdict> table2_verdicts(const sim::ExperimentResult& table2);

}  // namespace acda::studies

#include "acda/studies/ordering_verdicts.hpp"

#include <algorithm>
#include <stdexcept>

namespace acda::studies {

namespace {

using estimation::MeasurementMode;
using sim::ClaimDirection;

const std::vector<double>& errors_of(const sim::EstimationStudyResult& table1,
                                     const sim::EstimationRowKey& key) {
  const auto found = std::find_if(table1.rows.begin(), table1.rows.end(),
                                  [&](const sim::EstimationRow& row) { return row.key == key; });
  if (found == table1.rows.end())
    throw std::out_of_range("no Table I row " + key.estimator + " " + sim::mode_label(key));
  return table1.errors_m.at(static_cast<std::size_t>(found - table1.rows.begin()));
}

std::vector<double> rssi_of(const sim::ExperimentResult& table2, std::size_t arm) {
  std::vector<double> values;
  for (const sim::RealizationMetrics& m : table2.metrics.at(arm))
    values.push_back(m.rssi_true_mean_dbm);
  return values;
}

std::vector<double> angle_error_of(const sim::ExperimentResult& table2, std::size_t arm) {
  std::vector<double> values;
  for (const sim::RealizationMetrics& m : table2.metrics.at(arm))
    values.push_back(0.5 * (m.antenna_error_mean_abs_rad[0] + m.antenna_error_mean_abs_rad[1]));
  return values;
}

}  // namespace

std::vector<OrderingVerdict> table1_verdicts(const sim::EstimationStudyResult& table1) {
  const std::string mpcm = "mpcm-ukf moment-matched";
  const std::vector<double>& fused = errors_of(table1, {mpcm, MeasurementMode::kFused});
  const std::vector<double>& gps = errors_of(table1, {mpcm, MeasurementMode::kGps});
  const std::vector<double>& rssi = errors_of(table1, {mpcm, MeasurementMode::kRssi});
  const std::vector<double>& raw = errors_of(table1, {"raw gps", MeasurementMode::kGps});
  const std::vector<double>& pf_gps = errors_of(table1, {"particle filter", MeasurementMode::kGps});
  const std::vector<double>& pf_fused = errors_of(table1, {"particle filter", MeasurementMode::kFused});
  const std::string metric = "mean error (m)";
  const auto smaller = [&](const std::string& claim, const std::vector<double>& a,
                           const std::vector<double>& b) {
    return OrderingVerdict{"I", claim, metric, sim::judge_paired(a, b, ClaimDirection::kFirstSmaller)};
  };
  return {smaller("fused < GPS only (moment-matched MPCM-UKF)", fused, gps),
          smaller("GPS only < raw GPS (moment-matched MPCM-UKF)", gps, raw),
          smaller("raw GPS < RSSI only (moment-matched MPCM-UKF)", raw, rssi),
          smaller("particle filter < moment-matched MPCM-UKF (GPS only)", pf_gps, gps),
          smaller("particle filter < moment-matched MPCM-UKF (fused)", pf_fused, fused)};
}

std::vector<OrderingVerdict> table2_verdicts(const sim::ExperimentResult& table2) {
  std::vector<OrderingVerdict> verdicts;
  const std::string rssi_metric = "mean RSSI (dBm)", angle_metric = "angle error (rad)";
  for (std::size_t a = 0; a < table2.arms.size(); ++a) {
    const std::string& name = table2.arms[a];
    if (name.rfind("learned", 0) != 0)
      continue;
    const std::size_t gps = table2.arm_index("gps-alignment");
    verdicts.push_back(
        {"II", name + " > gps-alignment", rssi_metric,
         sim::judge_paired(rssi_of(table2, a), rssi_of(table2, gps), ClaimDirection::kFirstLarger)});
    verdicts.push_back({"II", name + " < gps-alignment", angle_metric,
                        sim::judge_paired(angle_error_of(table2, a), angle_error_of(table2, gps),
                                          ClaimDirection::kFirstSmaller)});
  }
  const auto fused = std::find(table2.arms.begin(), table2.arms.end(), "learned-fused");
  const auto rssi_only = std::find(table2.arms.begin(), table2.arms.end(), "learned-rssi");
  if (fused != table2.arms.end() && rssi_only != table2.arms.end())
    verdicts.push_back(
        {"II", "learned-fused > learned-rssi", rssi_metric,
         sim::judge_paired(rssi_of(table2, static_cast<std::size_t>(fused - table2.arms.begin())),
                           rssi_of(table2, static_cast<std::size_t>(rssi_only - table2.arms.begin())),
                           ClaimDirection::kFirstLarger)});
  const auto oracle = std::find(table2.arms.begin(), table2.arms.end(), "oracle");
  if (oracle == table2.arms.end())
    return verdicts;
  const std::size_t o = static_cast<std::size_t>(oracle - table2.arms.begin());
  for (std::size_t a = 0; a < table2.arms.size(); ++a)
    if (a != o)
      verdicts.push_back(
          {"II", "oracle > " + table2.arms[a], rssi_metric,
           sim::judge_paired(rssi_of(table2, o), rssi_of(table2, a), ClaimDirection::kFirstLarger)});
  return verdicts;
}

}  // namespace acda::studies

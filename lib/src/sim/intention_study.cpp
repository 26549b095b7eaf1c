#include "acda/sim/intention_study.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "acda/memory.hpp"
#include "acda/require.hpp"

namespace acda::sim {

namespace {

constexpr int kRemoteUav = 1;

Eigen::Vector2d not_a_position() {
  return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
}

struct IntentionRealization {
  estimation::IntentionEstimate remote;
  IntentionTrace trace;  // filled on the traced realisation only
};

IntentionRealization run_one(const Scenario& flight, const IntentionStudyOptions& options, std::uint64_t seed,
                             bool keep_trace) {
  control::HoldHeadingController hold1, hold2;  // the antennas play no part in Table III
  const Realization realization = simulate(flight, seed, {&hold1, &hold2});
  IntentionRealization result;
  IntentionTrace& trace = result.trace;
  if (keep_trace) {
    trace.seed = seed;
    trace.step_s = flight.step_s;
    trace.truth.resize(kUavCount);
    trace.gps.resize(kUavCount);
    trace.smoothed.resize(kUavCount);
  }
  for (int uav = 0; uav < kUavCount; ++uav) {
    if (uav != kRemoteUav && !keep_trace)
      continue;
    const auto u = static_cast<std::size_t>(uav);
    estimation::IntentionEstimator estimator(flight.step_s, options.intention);
    for (const StepRecord& record : realization.steps) {
      if (record.gps_m[u])
        estimator.add_position(*record.gps_m[u]);
      else
        estimator.add_missing();
      if (keep_trace) {
        trace.truth[u].push_back(record.true_state[u]);
        trace.gps[u].push_back(record.gps_m[u].value_or(not_a_position()));
        trace.smoothed[u].push_back(estimator.smoothed_position().value_or(not_a_position()));
      }
    }
    if (uav == kRemoteUav)
      result.remote = estimator.estimate();
  }
  return result;
}

using estimation::IntentionEstimate;
using model::MobilityModel;

/// A row of Table III: its names, its true value in the scenario's pdfs, its value in an estimate (NaN
/// when undefined).
struct RowSpec {
  const char* quantity;
  const char* symbol;
  const char* unit;
  double (*truth)(const MobilityModel&);
  double (*estimate)(const IntentionEstimate&);
};

// In the order of IntentionQuantity.
const RowSpec kRows[kIntentionQuantities] = {
    {"speed mean", "mu_v", "m/s",  // U[a, b]: mean (a + b) / 2
     [](const MobilityModel& m) { return m.mean_speed_mps(); },
     [](const IntentionEstimate& e) { return e.speed_mean_mps; }},
    {"speed variance", "sigma_v^2", "m^2/s^2",  // U[a, b]: variance (b - a)^2 / 12
     [](const MobilityModel& m) { return m.speed_variance(); },
     [](const IntentionEstimate& e) { return e.speed_variance; }},
    {"curvature mean", "mu_2", "1/m", [](const MobilityModel& m) { return m.mean_curvature_per_m(); },
     [](const IntentionEstimate& e) { return e.curvature_mean_per_m; }},
    {"curvature variance", "sigma_2^2", "1/m^2",
     [](const MobilityModel& m) { return m.curvature_variance(); },
     [](const IntentionEstimate& e) { return e.curvature_variance; }},
    {"switch rate (eq. 34)", "lambda_2", "1/s", [](const MobilityModel& m) { return m.switch_rate_per_s; },
     [](const IntentionEstimate& e) { return e.switch_rate_per_s; }},
    {"switch rate (grid-corrected)", "lambda_2", "1/s",
     [](const MobilityModel& m) { return m.switch_rate_per_s; },
     [](const IntentionEstimate& e) {
       return e.grid_corrected_switch_rate_per_s.value_or(std::numeric_limits<double>::quiet_NaN());
     }},
    {"mean maneuver duration", "1/lambda_2", "s", [](const MobilityModel& m) { return m.mean_duration_s(); },
     [](const IntentionEstimate& e) { return e.mean_duration_s; }},
};

/// Each row's mean and standard error over the estimates.
void summarise_rows(std::span<IntentionRow> rows, std::span<const IntentionEstimate> estimates) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<double> values;
    for (const IntentionEstimate& e : estimates)
      values.push_back(kRows[i].estimate(e));
    rows[i].estimated = mean_with_error(values);
  }
}

}  // namespace

void IntentionStudyOptions::validate(const std::string& prefix) const {
  if (realizations < 1)
    throw InvalidArgument(prefix + "realizations", std::to_string(realizations), "must be >= 1");
  require_seed_range(prefix + "first_seed", first_seed, realizations);
  if (traced_realization < 0 || traced_realization >= realizations)
    throw InvalidArgument(prefix + "traced_realization", std::to_string(traced_realization),
                          "must be in [0, realizations)");
  require_positive(prefix + "duration_s", duration_s);
  resolve_jobs(jobs, prefix + "jobs");
  intention.validate();
}

std::vector<IntentionRow> intention_rows(const model::MobilityModel& truth) {
  std::vector<IntentionRow> rows;
  for (const RowSpec& spec : kRows)
    rows.push_back({spec.quantity, spec.symbol, spec.unit, spec.truth(truth), {}});
  return rows;
}

std::vector<IntentionRow> intention_rows(const model::MobilityModel& truth,
                                         std::span<const IntentionEstimate> estimates) {
  std::vector<IntentionRow> rows = intention_rows(truth);
  summarise_rows(rows, estimates);
  return rows;
}

model::MobilityModel estimated_mobility(const IntentionStudyResult& result) {
  return estimated_mobility(result.rows);
}

model::MobilityModel estimated_mobility(std::span<const IntentionRow> rows) {
  if (rows.size() != kIntentionQuantities)
    throw InvalidArgument(
        "estimated mobility", std::to_string(rows.size()) + " rows",
        "must have one per Table III quantity (" + std::to_string(kIntentionQuantities) + ")");
  const auto mean = [&](IntentionQuantity quantity) {
    return rows[static_cast<std::size_t>(quantity)].estimated.mean;
  };
  model::MobilityModel mobility;
  // eqs. (30)-(31) as corrected in the paper's notes
  const double spread = std::sqrt(3.0 * mean(IntentionQuantity::kSpeedVariance));
  mobility.speed_min_mps = mean(IntentionQuantity::kSpeedMean) - spread;
  mobility.speed_max_mps = mean(IntentionQuantity::kSpeedMean) + spread;
  mobility.curvature_mean_per_m = mean(IntentionQuantity::kCurvatureMean);
  mobility.curvature_std_per_m = std::sqrt(mean(IntentionQuantity::kCurvatureVariance));
  mobility.switch_rate_per_s = mean(IntentionQuantity::kSwitchRate);
  mobility.validate("estimated mobility.");
  return mobility;
}

IntentionStudyResult run_intention_study(const Scenario& scenario, const IntentionStudyOptions& options,
                                         const IndexProgress& progress) {
  options.validate();
  Scenario flight = scenario;
  flight.duration_s = options.duration_s;
  flight.validate();
  const auto start = std::chrono::steady_clock::now();
  std::vector<IntentionRealization> runs(static_cast<std::size_t>(options.realizations));
  for_each_index(
      options.realizations, options.jobs,
      [&](int r) {
        runs[static_cast<std::size_t>(r)] =
            run_one(flight, options, options.first_seed + static_cast<std::uint64_t>(r),
                    r == options.traced_realization);
      },
      progress);
  IntentionStudyResult result;
  result.rows = intention_rows(flight.uavs[kRemoteUav].mobility);
  for (int r = 0; r < options.realizations; ++r) {
    result.seeds.push_back(options.first_seed + static_cast<std::uint64_t>(r));
    result.estimates.push_back(runs[static_cast<std::size_t>(r)].remote);
  }
  summarise_rows(result.rows, result.estimates);
  result.traced = std::move(runs[static_cast<std::size_t>(options.traced_realization)].trace);
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

IntentionStudyResult merge_intention_results(std::vector<IntentionStudyResult> parts) {
  if (parts.empty())
    throw std::invalid_argument("merge_intention_results: no parts");
  IntentionStudyResult merged = std::move(parts.front());
  for (std::size_t p = 1; p < parts.size(); ++p) {
    merged.seeds.insert(merged.seeds.end(), parts[p].seeds.begin(), parts[p].seeds.end());
    merged.estimates.insert(merged.estimates.end(), parts[p].estimates.begin(), parts[p].estimates.end());
    merged.time_s = std::max(merged.time_s, parts[p].time_s);
  }
  summarise_rows(merged.rows, merged.estimates);
  return merged;
}

}  // namespace acda::sim

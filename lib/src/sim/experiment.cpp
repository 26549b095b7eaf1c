#include "acda/sim/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "acda/error.hpp"
#include "acda/memory.hpp"
#include "acda/sim/parallel.hpp"

namespace acda::sim {

void ExperimentOptions::validate(const std::string& prefix) const {
  if (realizations < 1)
    throw InvalidArgument(prefix + "realizations", std::to_string(realizations), "must be >= 1");
  require_seed_range(prefix + "first_seed", first_seed, realizations);
  if (metrics_from_step < 0)
    throw InvalidArgument(prefix + "metrics_from_step", std::to_string(metrics_from_step), "must be >= 0");
  resolve_jobs(jobs, prefix + "jobs");
}

RealizationRun run_realization(const Scenario& scenario, const ExperimentArm& arm, std::uint64_t seed) {
  RealizationRun run;
  std::array<control::AntennaController*, kUavCount> driving{};
  for (int uav = 0; uav < kUavCount; ++uav) {
    run.controllers[static_cast<std::size_t>(uav)] = arm.make(scenario, uav);
    driving[static_cast<std::size_t>(uav)] = run.controllers[static_cast<std::size_t>(uav)].get();
  }
  run.realization = simulate(scenario, seed, driving);
  return run;
}

MeanWithError mean_with_error(const std::vector<double>& values) {
  MeanWithError result;
  if (values.empty())
    return result;
  const double n = static_cast<double>(values.size());
  for (double v : values)
    result.mean += v / n;
  if (values.size() < 2)
    return result;
  double squares = 0.0;
  for (double v : values)
    squares += (v - result.mean) * (v - result.mean);
  result.standard_error = std::sqrt(squares / (n - 1.0) / n);
  return result;
}

namespace {

template <class Metric>
MeanWithError summarise(const std::vector<RealizationMetrics>& metrics, Metric metric) {
  std::vector<double> values;
  for (const RealizationMetrics& m : metrics)
    values.push_back(metric(m));
  return mean_with_error(values);
}

ArmSummary summarise_arm(const std::string& name, const std::vector<RealizationMetrics>& metrics) {
  ArmSummary s;
  s.name = name;
  s.rssi_true_dbm = summarise(metrics, [](const RealizationMetrics& m) { return m.rssi_true_mean_dbm; });
  for (std::size_t uav = 0; uav < kUavCount; ++uav) {
    s.rssi_measured_dbm[uav] =
        summarise(metrics, [uav](const RealizationMetrics& m) { return m.rssi_measured_mean_dbm[uav]; });
    s.antenna_error_rad[uav] =
        summarise(metrics, [uav](const RealizationMetrics& m) { return m.antenna_error_mean_abs_rad[uav]; });
  }
  s.antenna_error_both_rad = summarise(metrics, [](const RealizationMetrics& m) {
    return 0.5 * (m.antenna_error_mean_abs_rad[0] + m.antenna_error_mean_abs_rad[1]);
  });
  return s;
}

}  // namespace

std::size_t ExperimentResult::arm_index(const std::string& name) const {
  const auto found = std::find(arms.begin(), arms.end(), name);
  if (found == arms.end())
    throw std::out_of_range("no arm " + name);
  return static_cast<std::size_t>(found - arms.begin());
}

MeanWithError ExperimentResult::paired_rssi_difference(std::size_t a, std::size_t b) const {
  std::vector<double> differences;
  for (std::size_t r = 0; r < seeds.size(); ++r)
    differences.push_back(metrics.at(a).at(r).rssi_true_mean_dbm - metrics.at(b).at(r).rssi_true_mean_dbm);
  return mean_with_error(differences);
}

std::string ExperimentResult::report() const {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %22s %22s %22s\n", "controller", "mean RSSI (dBm)",
                "|theta-gamma| uav1", "|theta-gamma| uav2");
  out << seeds.size() << " realisations, " << time_s << " s\n" << line;
  for (const ArmSummary& s : summaries) {
    std::snprintf(line, sizeof line, "%-24s %12.3f +- %6.3f %12.4f +- %6.4f %12.4f +- %6.4f\n",
                  s.name.c_str(), s.rssi_true_dbm.mean, s.rssi_true_dbm.standard_error,
                  s.antenna_error_rad[0].mean, s.antenna_error_rad[0].standard_error,
                  s.antenna_error_rad[1].mean, s.antenna_error_rad[1].standard_error);
    out << line;
  }
  return out.str();
}

std::ostream& operator<<(std::ostream& out, const ExperimentResult& result) {
  return out << result.report();
}

ExperimentResult run_experiment(const Scenario& scenario, const std::vector<ExperimentArm>& arms,
                                const ExperimentOptions& options, const ExperimentProgress& progress) {
  scenario.validate();
  options.validate();
  if (options.metrics_from_step >= scenario.step_count())
    throw InvalidArgument("experiment.metrics_from_step", std::to_string(options.metrics_from_step),
                          "must be below the flight's " + std::to_string(scenario.step_count()) + " steps");
  for (const ExperimentArm& arm : arms)
    if (!arm.make)
      throw InvalidArgument("experiment.arms." + arm.name, "no factory", "must make controllers");
  const auto start = std::chrono::steady_clock::now();
  ExperimentResult result;
  for (int r = 0; r < options.realizations; ++r)
    result.seeds.push_back(options.first_seed + static_cast<std::uint64_t>(r));
  result.metrics.resize(arms.size());
  const int realizations = options.realizations;
  for (std::size_t a = 0; a < arms.size(); ++a) {
    result.arms.push_back(arms[a].name);
    result.metrics[a].resize(static_cast<std::size_t>(realizations));
  }
  // Task i is arm i / R on seed i % R, each writing its own slot.
  for_each_index(
      static_cast<int>(arms.size()) * realizations, options.jobs,
      [&](int i) {
        const auto a = static_cast<std::size_t>(i / realizations);
        const auto r = static_cast<std::size_t>(i % realizations);
        const RealizationRun run = run_realization(scenario, arms[a], result.seeds[r]);
        result.metrics[a][r] = realization_metrics(run.realization, options.metrics_from_step);
      },
      progress);
  for (std::size_t a = 0; a < arms.size(); ++a)
    result.summaries.push_back(summarise_arm(arms[a].name, result.metrics[a]));
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

ExperimentResult merge_experiment_results(std::vector<ExperimentResult> parts) {
  if (parts.empty())
    throw std::invalid_argument("merge_experiment_results: no parts");
  ExperimentResult merged = std::move(parts.front());
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const ExperimentResult& part = parts[p];
    if (part.arms != merged.arms)
      throw std::invalid_argument("merge_experiment_results: parts with different arms");
    merged.seeds.insert(merged.seeds.end(), part.seeds.begin(), part.seeds.end());
    for (std::size_t a = 0; a < merged.arms.size(); ++a)
      merged.metrics[a].insert(merged.metrics[a].end(), part.metrics[a].begin(), part.metrics[a].end());
    merged.time_s = std::max(merged.time_s, part.time_s);
  }
  merged.summaries.clear();
  for (std::size_t a = 0; a < merged.arms.size(); ++a)
    merged.summaries.push_back(summarise_arm(merged.arms[a], merged.metrics[a]));
  return merged;
}

}  // namespace acda::sim

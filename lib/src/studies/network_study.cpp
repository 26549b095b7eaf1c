#include "acda/studies/network_study.hpp"

#include <algorithm>

#include "acda/error.hpp"

namespace acda::studies {

void NetworkStudySpec::validate() const {
  if (predictors.empty())
    throw InvalidArgument("network.predictors", "[]", "must name at least one predictor");
  for (std::size_t p = 0; p < predictors.size(); ++p) {
    sim::network_predictor_registry().factory("network.predictors", predictors[p]);
    if (std::find(predictors.begin(), predictors.begin() + static_cast<long>(p), predictors[p]) !=
        predictors.begin() + static_cast<long>(p))
      throw InvalidArgument("network.predictors", "\"" + predictors[p] + "\"", "is named twice");
  }
  if (realizations < 1)
    throw InvalidArgument("network.realizations", std::to_string(realizations), "must be >= 1");
  sim::resolve_jobs(jobs, "network.jobs");
}

NetworkStudyResult run_network_study(const sim::NetworkScenario& scenario, const NetworkStudySpec& spec,
                                     const sim::IndexProgress& progress) {
  scenario.validate();
  spec.validate();
  NetworkStudyResult result;
  result.predictors = spec.predictors;
  for (int r = 0; r < spec.realizations; ++r)
    result.seeds.push_back(spec.first_seed + static_cast<std::uint64_t>(r));
  const auto predictor_count = static_cast<int>(spec.predictors.size());
  result.metrics.assign(spec.predictors.size(), std::vector<sim::NetworkMetrics>(result.seeds.size()));
  result.first_realizations.resize(spec.predictors.size());
  std::vector<sim::NetworkPredictorFactory> factories;
  for (const std::string& name : spec.predictors)
    factories.push_back(sim::network_predictor_registry().factory("network.predictors", name));
  // Task i: predictor i % P on seed i / P, written into its own slot.
  sim::for_each_index(
      predictor_count * spec.realizations, spec.jobs,
      [&](int task) {
        const auto p = static_cast<std::size_t>(task % predictor_count);
        const auto r = static_cast<std::size_t>(task / predictor_count);
        sim::NetworkRealization realization = sim::simulate_network(scenario, result.seeds[r], factories[p]);
        result.metrics[p][r] = sim::network_metrics(realization, scenario.link_threshold_dbm);
        if (r == 0)
          result.first_realizations[p] = std::move(realization);
      },
      progress);
  return result;
}

EstimatedPdfScenario with_pdfs_estimated(const sim::NetworkScenario& scenario, const NetworkStudySpec& spec,
                                         int flights) {
  if (flights < 1)
    throw InvalidArgument("network.estimated_pdf_flights", std::to_string(flights), "must be >= 1");
  sim::ClimbIntentionStudyOptions study;
  study.first_seed = spec.first_seed + static_cast<std::uint64_t>(spec.realizations);
  study.realizations = flights;
  study.jobs = spec.jobs;
  EstimatedPdfScenario result{scenario, sim::run_climb_intention_study(scenario, study)};
  result.scenario = sim::with_estimated_pdfs(scenario, result.estimate);
  return result;
}

}  // namespace acda::studies

#include "acda/studies/study_runner.hpp"

namespace acda::studies {

sim::ExperimentResult InProcessRunner::run_experiment(const sim::Scenario& scenario,
                                                      const std::vector<sim::ExperimentArm>& arms,
                                                      const sim::ExperimentOptions& options,
                                                      const std::string&) {
  return sim::run_experiment(scenario, arms, options);
}

sim::EstimationStudyResult InProcessRunner::run_estimation_study(const sim::Scenario& scenario,
                                                                 const sim::EstimationStudyOptions& options,
                                                                 const std::string&) {
  return sim::run_estimation_study(scenario, options);
}

sim::IntentionStudyResult InProcessRunner::run_intention_study(const sim::Scenario& scenario,
                                                               const sim::IntentionStudyOptions& options,
                                                               const std::string&) {
  return sim::run_intention_study(scenario, options);
}

}  // namespace acda::studies

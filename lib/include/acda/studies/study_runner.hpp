#pragma once
// How a study's realisations are run. A protocol (studies/reproduce.hpp) asks a StudyRunner for each
// experiment, estimation study and intention study it needs; the runner decides where the realisations
// run: InProcessRunner on this process's threads (what a library user gets), the acda app over the ranks
// of an MPI job. Whatever the runner, a study's result is that of sim::run_experiment /
// run_estimation_study / run_intention_study on the same scenario and options (times aside), on every
// process that calls it.
#include <string>
#include <vector>

#include "acda/sim/estimation_study.hpp"
#include "acda/sim/experiment.hpp"
#include "acda/sim/intention_study.hpp"

namespace acda::studies {

/// Where the studies of realisations run: on this process (InProcessRunner), or spread (e.g. over MPI ranks).
class StudyRunner {
 public:
  virtual ~StudyRunner() = default;

  /// Every arm on options' seeds (Table II and its variants). `label` names the study for a progress
  /// display (empty: the caller wants none). Throws what sim::run_experiment throws.
  virtual sim::ExperimentResult run_experiment(const sim::Scenario& scenario,
                                               const std::vector<sim::ExperimentArm>& arms,
                                               const sim::ExperimentOptions& options,
                                               const std::string& label) = 0;
  /// Table I's estimators on options' seeds; as run_experiment.
  virtual sim::EstimationStudyResult run_estimation_study(const sim::Scenario& scenario,
                                                          const sim::EstimationStudyOptions& options,
                                                          const std::string& label) = 0;
  /// Table III's flights on options' seeds; as run_experiment.
  virtual sim::IntentionStudyResult run_intention_study(const sim::Scenario& scenario,
                                                        const sim::IntentionStudyOptions& options,
                                                        const std::string& label) = 0;

  /// Whether this process runs the parts of a protocol that have no realisations to spread (the backend
  /// comparison), and so holds the complete result. True but on the other ranks of a spread run.
  virtual bool runs_unspread_parts() const { return true; }
};

/// The studies on this process, on options.jobs threads; labels unused (no progress display).
class InProcessRunner final : public StudyRunner {
 public:
  sim::ExperimentResult run_experiment(const sim::Scenario& scenario,
                                       const std::vector<sim::ExperimentArm>& arms,
                                       const sim::ExperimentOptions& options,
                                       const std::string& label) override;
  sim::EstimationStudyResult run_estimation_study(const sim::Scenario& scenario,
                                                  const sim::EstimationStudyOptions& options,
                                                  const std::string& label) override;
  sim::IntentionStudyResult run_intention_study(const sim::Scenario& scenario,
                                                const sim::IntentionStudyOptions& options,
                                                const std::string& label) override;
};

}  // namespace acda::studies

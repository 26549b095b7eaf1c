#pragma once
// The parts of the reproduction protocol (`acda reproduce`) beyond Tables I-III as they stand: the arms and
// scenarios of its extra Table II runs. run_reproduce (reproduce.hpp) runs them; these say what is run.
#include <string>
#include <vector>

#include "acda/sim/experiment.hpp"
#include "acda/studies/control_settings.hpp"

namespace acda::studies {

/// Table II's learned arms (learned-rssi, learned-fused) with `settings`, each renamed with `suffix`, their
/// controllers made for `believed` (the scenario with the pdfs the controllers assume) when it is given,
/// else for the scenario flown.
std::vector<sim::ExperimentArm> learned_arms(const ControlSettings& settings, const std::string& suffix,
                                             const sim::Scenario* believed = nullptr);

/// The learned arms with other new-maneuver points than `settings`' MPCM, then with the paper's tracker:
/// Monte Carlo of as many samples as the MPCM rule has points (" (monte carlo N)"), the unscented
/// transform (" (unscented)"), and the MPCM-UKF with the remote antenna on its optimum (" (the paper's
/// tracker)"): the rows of backends.csv.
std::vector<sim::ExperimentArm> backend_arms(const ControlSettings& settings);

/// `scenario` with UAV 2 starting `metres` from UAV 1, on the line between their starts (along +x when
/// they start at one point).
sim::Scenario with_separation(const sim::Scenario& scenario, double metres);

/// `scenario` with each UAV's belief of the other's mobility set to `estimated` (the loop of Fig. 3 closed).
sim::Scenario with_believed_mobility(const sim::Scenario& scenario, const model::MobilityModel& estimated);

}  // namespace acda::studies

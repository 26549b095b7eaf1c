#include "acda/studies/policy_problems.hpp"

#include <algorithm>
#include <cmath>

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include "acda/control/golden_section_optimizer.hpp"
#include "acda/control/gps_alignment_controller.hpp"
#include "acda/control/optimizer_registry.hpp"
#include "acda/error.hpp"
#include "acda/model/angles.hpp"
#include "acda/random.hpp"
#include "acda/sim/simulator.hpp"
#include "acda/studies/control_settings.hpp"
#include "acda/uq/backend_registry.hpp"

namespace acda::studies {

const char* to_string(PolicyProblemSource source) {
  return source == PolicyProblemSource::kRandomGeometry ? "random geometry" : "study flight";
}

std::string PolicyProblemSet::name() const {
  return std::string(to_string(source)) + "; N = " + std::to_string(look_ahead_steps) + "; " + backend;
}

std::vector<PolicyProblemSet> policy_problem_sets(const std::vector<int>& look_ahead_steps,
                                                  const std::vector<std::string>& backends) {
  std::vector<PolicyProblemSet> sets;
  for (const PolicyProblemSource source :
       {PolicyProblemSource::kRandomGeometry, PolicyProblemSource::kStudyFlight})
    for (const int steps : look_ahead_steps)
      for (const std::string& backend : backends)
        sets.push_back({source, steps, backend});
  return sets;
}

namespace {

/// Drawn in one sequence, so that geometry r is the same whatever block of them a process runs.
std::vector<control::ValueInputs> random_geometries(int first, int count) {
  Rng rng = make_stream(2020, 5);
  boost::random::uniform_real_distribution<double> angle(-model::kPi, model::kPi), range(20.0, 300.0),
      speed(10.0, 15.0);
  boost::random::normal_distribution<double> curvature(0.0, 0.01);
  std::vector<control::ValueInputs> inputs;
  for (int i = 0; i < first + count; ++i) {
    control::ValueInputs in;
    const double bearing = angle(rng), distance = range(rng);
    in.local_state = model::UavState(0.0, 0.0, angle(rng));
    in.local_maneuver = {speed(rng), curvature(rng)};
    in.remote_state = model::UavState(distance * std::cos(bearing), distance * std::sin(bearing), angle(rng));
    in.remote_maneuver = {speed(rng), curvature(rng)};
    in.own_parameters = {13.0, -10.0, 0.3};
    in.local_antenna_heading_rad = bearing + 0.3 + 0.4 * angle(rng) / model::kPi;  // within 0.4 rad of gamma
    if (i >= first)
      inputs.push_back(in);
  }
  return inputs;
}

/// Problem r: step 5 + 7 r mod (K - 10) of realisation r + 1, both antennas on GPS alignment.
std::vector<control::ValueInputs> flight_steps(const sim::Scenario& scenario, int first, int count) {
  const int steps = scenario.step_count();
  const auto& antenna = scenario.uavs[0].antenna;
  std::vector<control::ValueInputs> inputs;
  for (int r = first; r < first + count; ++r) {
    control::GpsAlignmentController local, remote;
    const sim::Realization flight =
        sim::simulate(scenario, static_cast<std::uint64_t>(r + 1), {&local, &remote});
    const int span = std::max(steps - 10, 1);
    const sim::StepRecord& step =
        flight.steps[static_cast<std::size_t>(std::min(5 + (7 * r) % span, steps - 1))];
    control::ValueInputs in;
    in.local_state = step.true_state[0];
    in.local_maneuver = step.maneuver[0];
    in.local_antenna_heading_rad = step.antenna_heading_rad[0];
    in.remote_state = step.true_state[1];
    in.remote_maneuver = step.maneuver[1];
    in.own_parameters = {antenna.pattern.gain_max_dbi, antenna.pattern.gain_min_dbi,
                         antenna.environment_shift_rad};
    inputs.push_back(in);
  }
  return inputs;
}

}  // namespace

std::vector<control::ValueInputs> policy_problem_inputs(const sim::Scenario& scenario,
                                                        PolicyProblemSource source, int first, int count) {
  return source == PolicyProblemSource::kRandomGeometry ? random_geometries(first, count)
                                                        : flight_steps(scenario, first, count);
}

control::LookAheadValueFunction policy_value_function(const sim::Scenario& scenario,
                                                      const PolicyProblemSet& set) {
  control::ValueFunctionOptions options;
  options.window.steps = set.look_ahead_steps;
  options.backend = uq::make_backend(set.backend, {.size = 3, .seed = 1, .dimension = 2}, "backends");
  return control::LookAheadValueFunction(options, fit_setup(scenario, 0).model, scenario.uavs[1].mobility);
}

PolicyReference verified_reference(const control::ScalarObjective& objective, double rate_limit_radps,
                                   const ReferenceOptions& options) {
  if (options.grid_points < 3)
    throw InvalidArgument("grid_points", std::to_string(options.grid_points), "must be >= 3");
  if (options.check_evaluations < 3)
    throw InvalidArgument("check_evaluations", std::to_string(options.check_evaluations), "must be >= 3");
  if (!(options.tolerance > 0.0 && options.tolerance < 1.0))
    throw InvalidArgument("tolerance", std::to_string(options.tolerance), "must be in (0, 1)");
  PolicyReference reference;
  control::CountedObjective counted(objective);
  const int n = options.grid_points;
  const double spacing = 2.0 * rate_limit_radps / (n - 1);
  const auto rate_at = [&](int j) { return j == n - 1 ? rate_limit_radps : -rate_limit_radps + j * spacing; };
  std::vector<double> grid(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    grid[static_cast<std::size_t>(j)] = counted.value(rate_at(j));
  const auto v = [&](int j) { return grid[static_cast<std::size_t>(j)]; };
  for (int j = 0; j < n; ++j) {  // every local maximum of the grid, refined inside its two cells
    if (!((j == 0 || v(j) > v(j - 1)) && (j == n - 1 || v(j) >= v(j + 1))))
      continue;
    ++reference.local_maxima;
    control::golden_section_maximize(counted, rate_at(std::max(j - 1, 0)), rate_at(std::min(j + 1, n - 1)),
                                     1e-10 * rate_limit_radps, counted.evaluations() + 200);
  }
  reference.grid_rate_radps = reference.rate_radps = counted.best_rate_radps();
  reference.grid_value = reference.value = counted.best_value();
  if (options.check_optimizer.empty())
    return reference;
  const auto check = control::make_optimizer(
      options.check_optimizer, {1e-10 * rate_limit_radps, options.check_evaluations}, "check_optimizer");
  const control::PolicyOptimizationSummary checked = check->maximize(objective, rate_limit_radps, 0.0);
  reference.check_rate_radps = checked.rate_radps;
  reference.check_value = checked.value;
  reference.verified = std::abs(checked.value - reference.grid_value) <=
                       options.tolerance * std::max(std::abs(reference.grid_value), 1.0);
  if (checked.value > reference.value) {
    reference.rate_radps = checked.rate_radps;
    reference.value = checked.value;
  }
  return reference;
}

}  // namespace acda::studies

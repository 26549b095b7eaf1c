#include "acda/studies/backend_comparison.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "acda/error.hpp"
#include "acda/estimation/running_moments.hpp"
#include "acda/model/flight_mappings_3d.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/uq/backend_registry.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::studies {

void BackendComparisonSpec::validate() const {
  auto require = [](const char* key, long long value, long long lo, long long hi) {
    if (value < lo || value > hi)
      throw InvalidArgument(key, std::to_string(value),
                            "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  uq::parse_distribution("speed", speed);
  uq::parse_distribution("curvature", curvature);
  if (!climb_rate.empty())
    uq::parse_distribution("climb_rate", climb_rate);
  require("steps", steps, 0, 1000);
  require("mpcm_max_points", mpcm_max_points, 1, 40);
  require("monte_carlo_max_exponent", monte_carlo_max_exponent, 1, 8);
  require("sobol_max_exponent", sobol_max_exponent, 4, 24);
  require("smolyak_max_level", smolyak_max_level, 1, 20);
  if (seed > static_cast<std::uint64_t>(INT64_MAX))
    throw InvalidArgument("seed", std::to_string(seed), "must be in [0, " + std::to_string(INT64_MAX) + "]");
  require("replicates", replicates, 1, 1000);
  for (std::size_t i = 0; i < extra_backends.size(); ++i) {
    const std::string field = "extra_backends[" + std::to_string(i) + "]";
    uq::backend_registry().factory(field + ".name", extra_backends[i].name);
    if (extra_backends[i].size < 1)
      throw InvalidArgument(field + ".size", std::to_string(extra_backends[i].size), "must be >= 1");
  }
}

std::vector<BackendChoice> compared_backends(const BackendComparisonSpec& s) {
  std::vector<BackendChoice> backends;
  for (int n = 1; n <= s.mpcm_max_points; ++n)
    backends.push_back({"mpcm", n});
  backends.push_back({"mpcm-offd", 1});
  backends.push_back({"unscented", 1});
  backends.push_back({"unscented-merwe", 1});
  for (int level = 1; level <= s.smolyak_max_level; ++level)
    backends.push_back({"smolyak", level});
  for (int k = 4; k <= s.sobol_max_exponent; k += 2)
    backends.push_back({"sobol", Eigen::Index{1} << k});
  Eigen::Index samples = 1;
  for (int k = 1; k <= s.monte_carlo_max_exponent; ++k)
    backends.push_back({"monte-carlo", samples *= 10});
  backends.insert(backends.end(), s.extra_backends.begin(), s.extra_backends.end());
  return backends;
}

namespace {

template <class Value>
Eigen::VectorXd as_vector(const Value& value) {
  if constexpr (std::is_arithmetic_v<Value>)
    return Eigen::VectorXd::Constant(1, value);
  else
    return value;
}

/// Whether the backend's points depend on its seed (Monte Carlo, a shifted Sobol set, a user's random
/// design): its sets for two seeds differ.
bool depends_on_seed(const BackendChoice& choice, const uq::JointDistribution& joint, std::uint64_t seed) {
  const auto set_of = [&](std::uint64_t s) {
    return uq::make_backend(choice.name, {choice.size, s, joint.dimension()})->generate(joint).points;
  };
  return set_of(seed) != set_of(seed + 1);
}

template <class Mapping>
uq::ComparisonRow compare_choice(const Mapping& g, const uq::JointDistribution& joint,
                                 const BackendChoice& choice, const Eigen::VectorXd& reference,
                                 const BackendComparisonSpec& s) {
  const auto run = [&](std::uint64_t seed) {
    const auto backend = uq::make_backend(choice.name, {choice.size, seed, joint.dimension()});
    return uq::compare_backend(g, joint, *backend, reference);
  };
  return replicated_row(run, choice, joint, s);
}

/// The tensor Gauss rule of n points on every input of `joint`.
uq::WeightedPoints tensor_rule(const uq::JointDistribution& joint, int n) {
  return uq::MpcmBackend({std::vector<int>(static_cast<std::size_t>(joint.dimension()), n)}).generate(joint);
}

/// Every backend on one mapping. The reference is the Gauss rule of 60 points per input, accepted only when
/// the rule of 40 agrees with it to 12 significant digits.
template <class Mapping>
MappingResult compare_mapping(const std::string& name, const Mapping& g, const uq::JointDistribution& joint,
                              const BackendComparisonSpec& s) {
  auto mean_of = [&](int n) { return as_vector(uq::expectation(g, tensor_rule(joint, n)).mean); };
  const Eigen::VectorXd reference = mean_of(60), check = mean_of(40);
  const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
  if ((reference - check).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw std::runtime_error("uq compare: the reference of " + name +
                             " has fewer than 12 significant digits");
  MappingResult result{name, {}, 0.0, {0, 0}, static_cast<int>(joint.dimension())};
  const auto spread = uq::moments(g, tensor_rule(joint, 60));
  if constexpr (std::is_arithmetic_v<std::decay_t<decltype(spread.covariance)>>)
    result.largest_std = std::sqrt(spread.covariance);
  else
    result.largest_std = std::sqrt(spread.covariance.diagonal().maxCoeff());

  for (const BackendChoice& choice : compared_backends(s))
    result.rows.push_back(compare_choice(g, joint, choice, reference, s));

  for (int t = 0; t < 2; ++t)
    for (int n = 1; n <= 40 && result.mpcm_points_for[t] == 0; ++n)
      if ((mean_of(n) - reference).cwiseAbs().maxCoeff() <= kTargets[t])
        result.mpcm_points_for[t] = n;
  return result;
}

model::LinkLookAhead paper_link(int steps) {
  model::LinkLookAhead setting;  // papers/liu2020/README.md defaults: 40 m apart, theta_env 0.3 and -0.2 rad
  setting.window.steps = steps;
  setting.local_maneuver = {12.5, 0.0};
  setting.local_antenna.environment_shift_rad = 0.3;
  setting.remote_antenna.environment_shift_rad = -0.2;
  setting.remote_state = model::UavState(40.0, 0.0, 0.5);
  setting.local_antenna_heading_rad =
      model::optimal_antenna_heading(setting.local_state.head<2>(), setting.remote_state.head<2>(), 0.3);
  setting.remote_antenna_heading_rad =
      model::optimal_antenna_heading(setting.remote_state.head<2>(), setting.local_state.head<2>(), -0.2);
  return setting;
}

/// papers/liu2020/README.md's link in 3-D: the remote 10 m above the local UAV, each antenna with its
/// azimuth shift and an elevation shift of its own, pointed along its best axis.
model::LinkLookAhead3d paper_link_3d(int steps) {
  model::LinkLookAhead3d setting;
  setting.window.steps = steps;
  setting.local_maneuver = {12.5, 0.0};
  setting.local_antenna.azimuth_shift_rad = 0.3;
  setting.local_antenna.elevation_shift_rad = 0.1;
  setting.remote_antenna.azimuth_shift_rad = -0.2;
  setting.remote_antenna.elevation_shift_rad = -0.05;
  setting.remote_state = model::UavState3d(40.0, 0.0, 0.5, 110.0);
  const Eigen::Vector3d local = model::position_of(setting.local_state);
  const Eigen::Vector3d remote = model::position_of(setting.remote_state);
  setting.local_axis = model::optimal_pointing(local, remote, setting.local_antenna);
  setting.remote_axis = model::optimal_pointing(remote, local, setting.remote_antenna);
  return setting;
}

}  // namespace

long long MappingResult::mpcm_evaluations_for(int target) const {
  long long evaluations = 1;
  for (int i = 0; i < inputs; ++i)
    evaluations *= mpcm_points_for[target];
  return evaluations;
}

uq::ComparisonRow replicated_row(const std::function<uq::ComparisonRow(std::uint64_t seed)>& run,
                                 const BackendChoice& choice, const uq::JointDistribution& joint,
                                 const BackendComparisonSpec& s) {
  uq::ComparisonRow row = run(s.seed);
  if (s.replicates == 1 || !depends_on_seed(choice, joint, s.seed))
    return row;
  estimation::RunningMoments errors, seconds;
  errors.add(row.absolute_error);
  seconds.add(row.seconds);
  for (int r = 1; r < s.replicates; ++r) {
    const uq::ComparisonRow replicate = run(s.seed + static_cast<std::uint64_t>(r));
    errors.add(replicate.absolute_error);
    seconds.add(replicate.seconds);
  }
  row.absolute_error = errors.mean();
  row.absolute_error_std = std::sqrt(errors.variance());
  row.seconds = seconds.mean();
  row.replicates = s.replicates;
  return row;
}

std::vector<MappingResult> compare_backends(const BackendComparisonSpec& s) {
  s.validate();
  const uq::JointDistribution joint(
      {uq::parse_distribution("speed", s.speed), uq::parse_distribution("curvature", s.curvature)},
      {"speed", "curvature"});
  const model::UavState remote(40.0, 0.0, 0.5);
  std::vector<MappingResult> results;
  results.push_back(compare_mapping("one-step", model::OneStepPrediction{remote, 1.0}, joint, s));
  results.push_back(compare_mapping(
      "one-step-arc", model::OneStepPrediction{remote, 1.0, model::MotionIntegrator::kExactArc}, joint, s));
  // Positions only: the wrapped heading after N steps jumps by 2 pi inside the curvature's support (from
  // 3.5 sigma on, for N = 5), where no linear mean of an angle means anything.
  const model::MultiStepPrediction n_step{remote, 1.0, s.steps};
  results.push_back(compare_mapping(
      "n-step-position", [&n_step](const auto& m) -> Eigen::Vector2d { return n_step(m).template head<2>(); },
      joint, s));
  results.push_back(compare_mapping("discounted-rssi", model::DiscountedRssi(paper_link(s.steps)), joint, s));
  if (s.climb_rate.empty())
    return results;
  const uq::JointDistribution joint_3d(
      {uq::parse_distribution("speed", s.speed), uq::parse_distribution("curvature", s.curvature),
       uq::parse_distribution("climb_rate", s.climb_rate)},
      {"speed", "curvature", "climb_rate"});
  model::MultiStepPrediction3d n_step_3d;
  n_step_3d.state = model::UavState3d(40.0, 0.0, 0.5, 110.0);
  n_step_3d.steps = s.steps;
  results.push_back(compare_mapping("n-step-position-3d", n_step_3d, joint_3d, s));
  results.push_back(
      compare_mapping("discounted-rssi-3d", model::DiscountedRssi3d(paper_link_3d(s.steps)), joint_3d, s));
  return results;
}

}  // namespace acda::studies

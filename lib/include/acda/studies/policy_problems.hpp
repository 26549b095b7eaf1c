#pragma once
// The policy optimisers' problems in the solver comparison: value functions of eq. (25) from two sources,
// at several look-ahead lengths N and uncertainty backends, each with a reference maximum that is checked.
// - Random geometries: the two UAVs 20-300 m apart at a uniform bearing, headings uniform, speeds 10-15 m/s,
//   curvatures N(0, 0.01), the antenna within 0.4 rad of its optimum; learned parameters (13, -10, 0.3).
// - Study flights: a step of a realisation of the scenario (both antennas on GPS alignment, as the learned
//   controller starts), with the true states and maneuvers and UAV 1's true antenna parameters.
// Problem r of a source is the same whatever block of problems a process draws.
// The reference: V on a dense grid, every local maximum of the grid refined by golden section (the grid's
// multi-start), and a global method (a registered optimiser, NLopt's DIRECT-L by default) run apart; the
// reference is the better of the two, and it is verified when they agree.
#include <limits>
#include <string>
#include <vector>

#include "acda/control/policy_optimizer.hpp"
#include "acda/control/value_function.hpp"
#include "acda/sim/scenario.hpp"

namespace acda::studies {

/// Where a policy problem's inputs come from.
enum class PolicyProblemSource {
  kRandomGeometry,  ///< random geometries of the two UAVs and the antenna
  kStudyFlight,     ///< steps of the scenario's flights
};
/// "random geometry", "study flight".
const char* to_string(PolicyProblemSource source);

/// A family of value functions: a source, a look-ahead length and a backend of the remote's new maneuver.
struct PolicyProblemSet {
  PolicyProblemSource source = PolicyProblemSource::kRandomGeometry;  ///< where the inputs come from
  int look_ahead_steps = 5;                                           ///< N, >= 1
  std::string backend = "mpcm";  ///< a registered uncertainty backend (mpcm: 3 x 3 points)
  /// "random geometry; N = 5; mpcm".
  std::string name() const;
};

/// Every source x look-ahead x backend, the source outermost: the paper's (random geometry, N = 5, mpcm)
/// first when 5 is the first look-ahead and mpcm the first backend.
std::vector<PolicyProblemSet> policy_problem_sets(const std::vector<int>& look_ahead_steps,
                                                  const std::vector<std::string>& backends);

/// The inputs of problems [first, first + count) of `source` on `scenario` (valid).
std::vector<control::ValueInputs> policy_problem_inputs(const sim::Scenario& scenario,
                                                        PolicyProblemSource source, int first, int count);

/// The value function of `set` for UAV 1 of `scenario` (held rate, the paper's eq. 25).
control::LookAheadValueFunction policy_value_function(const sim::Scenario& scenario,
                                                      const PolicyProblemSet& set);

/// How a reference maximum is found and checked.
struct ReferenceOptions {
  int grid_points = 2001;  ///< of the dense grid over [-limit, limit], >= 3
  /// A registered policy optimiser run as the check ("" for none), with `check_evaluations` evaluations.
  std::string check_optimizer = "GN_DIRECT_L";
  int check_evaluations = 2000;  ///< >= 3
  /// The grid and the check agree when their values differ by at most this x max(|value|, 1 dBm).
  double tolerance = 1e-6;
};

/// A problem's reference maximum, and how it was found.
struct PolicyReference {
  double rate_radps = 0.0;  ///< the reference maximiser: the better of the grid's and the check's
  double value = 0.0;       ///< V there (dBm)
  ///@{
  /// The grid's (refined) maximiser and its value.
  double grid_rate_radps = 0.0, grid_value = 0.0;
  ///@}
  ///@{
  /// The check's maximiser and its value (NaN without a check).
  double check_rate_radps = std::numeric_limits<double>::quiet_NaN();
  double check_value = std::numeric_limits<double>::quiet_NaN();
  ///@}
  int local_maxima = 0;   ///< of V on the grid, >= 1
  bool verified = false;  ///< a check ran and agrees with the grid within the tolerance
};

/// The reference maximum of `objective` over [-limit, limit]. Throws acda::InvalidArgument for bad options
/// (naming "grid_points", "check_evaluations", "tolerance", or the check's name as "check_optimizer").
PolicyReference verified_reference(const control::ScalarObjective& objective, double rate_limit_radps,
                                   const ReferenceOptions& options = {});

}  // namespace acda::studies

#pragma once
// The comparison of uncertainty backends (`acda uq compare`, and the backend part of `acda reproduce`):
// every backend on the paper's mappings of the remote UAV's maneuver (one-step, exact-arc one-step, N-step
// position, discounted RSSI of eq. 26) and, beyond the paper, on their 3-D twins over speed, curvature and
// climb rate (N-step position and discounted RSSI in 3-D, flight_mappings_3d.hpp: three inputs, where
// MPCM-OFFD's fraction of the tensor grid applies), against a reference of at least 12 significant digits.
// The backends are named from the backend registry: the library's sweeps (MPCM 1x1..nxn, MPCM-OFFD, both
// unscented transforms, Smolyak levels, Sobol and Monte Carlo sizes) and any the spec adds, a user's own
// among them. A backend whose points depend on its seed is run `replicates` times, with seeds seed,
// seed + 1, ..., so that its row carries the mean error and its spread.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/uq/backend_comparison.hpp"

namespace acda::studies {

/// A registered backend at one size (its meaning is the backend's: `acda list backends`).
struct BackendChoice {
  std::string name;       ///< a registered backend's name
  Eigen::Index size = 3;  ///< its size parameter
};

/// The comparison of uncertainty backends: the mappings' inputs and the sweeps of every backend.
struct BackendComparisonSpec {
  std::string speed = "uniform:10,15";        ///< v of Table III (a uq::parse_distribution spec)
  std::string curvature = "normal:0,0.01";    ///< kappa of Table III
  int steps = 5;                              ///< N of the N-step prediction and of the look-ahead window
  int mpcm_max_points = 10;                   ///< MPCM 1x1 .. nxn, [1, 40]
  int monte_carlo_max_exponent = 6;           ///< Monte Carlo 10 .. 10^k, [1, 8]
  int sobol_max_exponent = 16;                ///< Sobol 2^4 .. 2^k, [4, 24]
  int smolyak_max_level = 8;                  ///< [1, 20]
  std::uint64_t seed = 1;                     ///< of the random backends' first replicate
  int replicates = 1;                         ///< runs of each random backend, [1, 1000]
  std::vector<BackendChoice> extra_backends;  ///< after the library's sweeps, in this order
  /// c of the 3-D mappings (a uq::parse_distribution spec; the swarm's default climb-rate pdf); "": the 2-D
  /// mappings alone.
  std::string climb_rate = "normal:0,1";
  /// Throws InvalidArgument naming the field (an unknown backend: "extra_backends[i].name").
  void validate() const;
};

/// The default comparison on the paper's 2-D mappings alone (no climb rate: no 3-D twins).
inline BackendComparisonSpec paper_mappings_only() {
  BackendComparisonSpec spec;
  spec.climb_rate.clear();
  return spec;
}

/// The errors 1e-3 and 1e-6 at which MPCM and Monte Carlo are compared.
inline constexpr double kTargets[2] = {1e-3, 1e-6};

/// The comparison's rows on one mapping.
struct MappingResult {
  std::string mapping;                  ///< the mapping's name
  std::vector<uq::ComparisonRow> rows;  ///< one per backend and size, in the order run
  double largest_std = 0.0;             ///< of the mapping's outputs, from the reference rule
  /// n of the smallest tensor rule of n points per input within kTargets (0: none up to 40).
  int mpcm_points_for[2] = {0, 0};
  int inputs = 2;  ///< the mapping's inputs: 2 (speed, curvature), 3 (and the climb rate)
  /// The evaluations of the rule of mpcm_points_for[target]: n^inputs.
  long long mpcm_evaluations_for(int target) const;
};

/// The backends a spec runs, in the order of the rows: the library's sweeps, then the spec's own.
std::vector<BackendChoice> compared_backends(const BackendComparisonSpec& spec);

/// The row of one backend, from run(seed), the comparison of the backend made with that seed: one run, or
/// for a backend whose points depend on its seed (its sets for seeds s.seed and s.seed + 1 differ), the mean
/// error and time over s.replicates runs with seeds s.seed, s.seed + 1, ..., and the errors' sample
/// deviation.
uq::ComparisonRow replicated_row(const std::function<uq::ComparisonRow(std::uint64_t seed)>& run,
                                 const BackendChoice& choice, const uq::JointDistribution& joint,
                                 const BackendComparisonSpec& s);

/// Every backend on every mapping. Validates the spec.
std::vector<MappingResult> compare_backends(const BackendComparisonSpec& spec);

}  // namespace acda::studies

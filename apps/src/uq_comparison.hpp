#pragma once
// `acda uq compare` and the backend part of `acda reproduce`: every uncertainty backend on the paper's
// mappings of the remote UAV's maneuver (one-step, exact-arc one-step, N-step position, discounted RSSI of
// eq. 26), against a reference of at least 12 significant digits.
#include <cstdint>
#include <string>
#include <vector>

#include "acda/uq/backend_comparison.hpp"

namespace acda::app {

/// The study's settings; every one a key of the optional TOML file.
struct CompareSettings {
  std::string speed = "uniform:10,15";      // v of Table III (PAPER-NOTES)
  std::string curvature = "normal:0,0.01";  // kappa of Table III
  int steps = 5;                            // N of the N-step prediction and of the look-ahead window
  int mpcm_max_points = 10;                 // MPCM 1x1 .. nxn
  int monte_carlo_max_exponent = 6;         // Monte Carlo 10 .. 10^k
  int sobol_max_exponent = 16;              // Sobol 2^4 .. 2^k
  int smolyak_max_level = 8;
  std::int64_t seed = 1;
};

/// The settings of a TOML file of these keys (empty name: the defaults). Throws acda::InvalidArgument.
CompareSettings load_compare_settings(const std::string& file);

/// The errors 1e-3 and 1e-6 at which MPCM and Monte Carlo are compared.
inline constexpr double kTargets[2] = {1e-3, 1e-6};

struct MappingResult {
  std::string mapping;
  std::vector<uq::ComparisonRow> rows;
  double largest_std = 0.0;         // of the mapping's outputs, from the reference rule
  int mpcm_points_for[2] = {0, 0};  // n of the smallest n x n rule within 1e-3, 1e-6 (0: none up to 40)
};

/// Every backend on every mapping.
std::vector<MappingResult> compare_backends(const CompareSettings& settings);

/// mapping,backend,evaluations,absolute_error,seconds
std::string comparison_csv(const std::vector<MappingResult>& results);
/// The MPCM-against-Monte-Carlo table, then every backend per mapping.
std::string comparison_markdown(const std::vector<MappingResult>& results, const CompareSettings& settings);

}  // namespace acda::app

#pragma once
// `acda uq compare` and the backend part of `acda reproduce`: the settings of the backend comparison
// (studies/backend_comparison.hpp) from a TOML file, and its results as CSV and Markdown.
#include <string>
#include <vector>

#include "acda/studies/backend_comparison.hpp"

namespace acda::app {

/// The comparison's spec from a TOML file of its keys (empty name: the defaults): speed, curvature, steps,
/// mpcm_max_points, monte_carlo_max_exponent, sobol_max_exponent, smolyak_max_level, seed, replicates,
/// extra_backends (["name" or "name:size", ...]). Throws acda::InvalidArgument.
studies::BackendComparisonSpec load_compare_settings(const std::string& file);

/// mapping,backend,evaluations,absolute_error,seconds,replicates,absolute_error_std
std::string comparison_csv(const std::vector<studies::MappingResult>& results);
/// The MPCM-against-Monte-Carlo table, then every backend per mapping.
std::string comparison_markdown(const std::vector<studies::MappingResult>& results,
                                const studies::BackendComparisonSpec& settings);

}  // namespace acda::app

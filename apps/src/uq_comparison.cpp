#include "uq_comparison.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <toml++/toml.h>

#include "acda/error.hpp"
#include "config_error.hpp"
#include "config_file.hpp"
#include "config_value.hpp"
#include "output_number.hpp"

namespace acda::app {

studies::BackendComparisonSpec load_compare_settings(const std::string& file) {
  studies::BackendComparisonSpec s;
  if (file.empty())
    return s;
  require_regular_file("--config", file);
  toml::table table;
  try {
    table = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw InvalidArgument("--config", file, std::string("must be a readable TOML file: ") + e.what());
  }
  // Each key reads its node into its field and says whether the node had the right type.
  auto text = [](std::string& field) {
    return [&field](const toml::node& node) {
      const auto value = node.value<std::string>();
      if (value)
        field = *value;
      return value.has_value();
    };
  };
  // An integer that does not fit the field is refused here, before a cast could wrap it into range.
  auto integer = [](auto& field) {
    return [&field](const toml::node& node) {
      using Field = std::decay_t<decltype(field)>;
      if (!node.is_integer())
        return false;
      const std::int64_t value = *node.value<std::int64_t>();
      if (!std::in_range<Field>(value))
        return false;
      field = static_cast<Field>(value);
      return true;
    };
  };
  // ["name" or "name:size", ...]: registered backends after the library's sweeps (size 3 when not given).
  auto backend_list = [](std::vector<studies::BackendChoice>& field) {
    return [&field](const toml::node& node) {
      const toml::array* array = node.as_array();
      if (array == nullptr)
        return false;
      for (const toml::node& element : *array) {
        const std::optional<std::string> text = element.value_exact<std::string>();
        if (!text)
          return false;
        const std::size_t colon = text->find(':');
        studies::BackendChoice choice{text->substr(0, colon), 3};
        if (colon != std::string::npos) {
          const std::string size = text->substr(colon + 1);
          if (size.empty() || size.size() > 12 || size.find_first_not_of("0123456789") != std::string::npos)
            return false;
          choice.size = std::stoll(size);
        }
        field.push_back(choice);
      }
      return true;
    };
  };
  const std::vector<std::pair<std::string, std::function<bool(const toml::node&)>>> keys = {
      {"speed", text(s.speed)},
      {"curvature", text(s.curvature)},
      {"steps", integer(s.steps)},
      {"mpcm_max_points", integer(s.mpcm_max_points)},
      {"monte_carlo_max_exponent", integer(s.monte_carlo_max_exponent)},
      {"sobol_max_exponent", integer(s.sobol_max_exponent)},
      {"smolyak_max_level", integer(s.smolyak_max_level)},
      {"seed", integer(s.seed)},
      {"replicates", integer(s.replicates)},
      {"extra_backends", backend_list(s.extra_backends)},
      {"climb_rate", text(s.climb_rate)},
  };
  const auto line_of = [&](const std::string& key) -> std::optional<int> {
    const toml::node* node = table.get(key);
    if (node == nullptr || node->source().begin.line == 0)
      return std::nullopt;
    return static_cast<int>(node->source().begin.line);
  };
  try {
    for (const auto& [key, node] : table) {
      bool known = false;
      for (const auto& [name, read] : keys) {
        if (name != key.str())
          continue;
        known = true;
        if (!read(node))
          throw InvalidArgument(std::string(key.str()), toml_text(node),
                                "must be a string (distributions), an integer in the key's range or, for "
                                "extra_backends, an array of \"name\" or \"name:size\" strings");
      }
      if (!known)
        throw InvalidArgument(std::string(key.str()), toml_text(node),
                              "unknown key; allowed: speed, curvature, steps, mpcm_max_points, "
                              "monte_carlo_max_exponent, sobol_max_exponent, smolyak_max_level, seed, "
                              "replicates, extra_backends, climb_rate");
    }
    s.validate();
  } catch (const InvalidArgument& error) {
    throw ConfigFileError(file, line_of(error.field()), error);
  }
  return s;
}

std::string comparison_csv(const std::vector<studies::MappingResult>& results) {
  std::ostringstream out;
  out << "mapping,backend,evaluations,absolute_error,seconds,replicates,absolute_error_std\n";
  for (const studies::MappingResult& r : results)
    for (const uq::ComparisonRow& row : r.rows)
      out << r.mapping << "," << row.backend << "," << row.evaluations << ","
          << number_text(row.absolute_error) << "," << number_text(row.seconds) << "," << row.replicates
          << "," << number_text(row.absolute_error_std) << "\n";
  return out.str();
}

std::string comparison_markdown(const std::vector<studies::MappingResult>& results,
                                const studies::BackendComparisonSpec& s) {
  std::ostringstream out;
  out << "# Uncertainty backends on the paper's mappings\n\n"
      << "Inputs: speed " << s.speed << ", curvature " << s.curvature;
  if (!s.climb_rate.empty())
    out << ", and the 3-D mappings' climb rate " << s.climb_rate;
  out << "; N = " << s.steps << ", seed " << s.seed
      << ". Error: largest absolute error over the outputs against the Gauss rule of 60 points per input "
         "(checked against 40 per input to 12 significant digits). Time: generate + evaluate.\n\n";
  out << "## Evaluations for the same error: MPCM against Monte Carlo\n\n"
      << "Monte Carlo needs M = (s / e)^2 samples for a root-mean-square error e (s: the largest standard "
         "deviation "
         "of the outputs, from the reference rule); MPCM needs the tensor rule of the smallest n points per "
         "input within e (n^2 evaluations on two inputs, n^3 on three).\n\n"
      << "| mapping | s | MPCM evals (1e-3) | MC evals (1e-3) | ratio | MPCM evals (1e-6) | MC evals (1e-6) "
         "| ratio |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const studies::MappingResult& r : results) {
    out << "| " << r.mapping << " | " << number_text(r.largest_std);
    for (int t = 0; t < 2; ++t) {
      const double monte_carlo = std::ceil(std::pow(r.largest_std / studies::kTargets[t], 2));
      const int n = r.mpcm_points_for[t];
      if (n == 0) {
        out << " | > " << number_text(std::pow(40.0, r.inputs)) << " | " << number_text(monte_carlo)
            << " | - ";
        continue;
      }
      const auto evaluations = static_cast<double>(r.mpcm_evaluations_for(t));
      out << " | " << number_text(evaluations) << " | " << number_text(monte_carlo) << " | "
          << number_text(std::round(monte_carlo / evaluations));
    }
    out << " |\n";
  }
  for (const studies::MappingResult& r : results) {
    out << "\n## " << r.mapping
        << "\n\n| backend | evaluations | absolute error | time (us) |\n|---|---|---|---|\n";
    for (const uq::ComparisonRow& row : r.rows)
      out << "| " << row.backend << " | " << row.evaluations << " | " << number_text(row.absolute_error)
          << " | " << number_text(std::round(row.seconds * 1e8) / 100.0) << " |\n";
  }
  return out.str();
}

}  // namespace acda::app

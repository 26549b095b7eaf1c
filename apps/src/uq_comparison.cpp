#include "uq_comparison.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <toml++/toml.h>

#include "acda/error.hpp"
#include "acda/model/paper_mappings.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/mpcm.hpp"
#include "acda/uq/mpcm_offd.hpp"
#include "acda/uq/smolyak.hpp"
#include "acda/uq/sobol_qmc.hpp"
#include "acda/uq/unscented.hpp"
#include "output_number.hpp"

namespace acda::app {

CompareSettings load_compare_settings(const std::string& file) {
  CompareSettings s;
  if (file.empty())
    return s;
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
      if (value < std::numeric_limits<Field>::min() || value > std::numeric_limits<Field>::max())
        return false;
      field = static_cast<Field>(value);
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
  };
  for (const auto& [key, node] : table) {
    bool known = false;
    for (const auto& [name, read] : keys) {
      if (name != key.str())
        continue;
      known = true;
      if (!read(node))
        throw InvalidArgument(std::string(key.str()), "wrong type or out of range",
                              "must be a string (distributions) or an integer in the key's range");
    }
    if (!known)
      throw InvalidArgument(std::string(key.str()), "unknown key",
                            "allowed: speed, curvature, steps, mpcm_max_points, monte_carlo_max_exponent, "
                            "sobol_max_exponent, smolyak_max_level, seed");
  }
  auto require = [](const char* key, long value, long lo, long hi) {
    if (value < lo || value > hi)
      throw InvalidArgument(key, std::to_string(value),
                            "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  require("steps", s.steps, 0, 1000);
  require("mpcm_max_points", s.mpcm_max_points, 1, 40);
  require("monte_carlo_max_exponent", s.monte_carlo_max_exponent, 1, 8);
  require("sobol_max_exponent", s.sobol_max_exponent, 4, 24);
  require("smolyak_max_level", s.smolyak_max_level, 1, 20);
  require("seed", s.seed, 0, INT64_MAX);
  return s;
}

namespace {

template <class Value>
Eigen::VectorXd as_vector(const Value& value) {
  if constexpr (std::is_arithmetic_v<Value>)
    return Eigen::VectorXd::Constant(1, value);
  else
    return value;
}

/// Every backend on one mapping. The reference is the 60 x 60 Gauss rule, accepted only when the 40 x 40
/// rule agrees with it to 12 significant digits.
template <class Mapping>
MappingResult compare_mapping(const std::string& name, const Mapping& g, const uq::JointDistribution& joint,
                              const CompareSettings& s) {
  auto mean_of = [&](int n) {
    return as_vector(uq::expectation(g, uq::MpcmBackend({{n, n}}).generate(joint)).mean);
  };
  const Eigen::VectorXd reference = mean_of(60), check = mean_of(40);
  const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
  if ((reference - check).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw std::runtime_error("uq compare: the reference of " + name +
                             " has fewer than 12 significant digits");
  MappingResult result{name, {}, 0.0, {0, 0}};
  const auto spread = uq::moments(g, uq::MpcmBackend({{60, 60}}).generate(joint));
  if constexpr (std::is_arithmetic_v<std::decay_t<decltype(spread.covariance)>>)
    result.largest_std = std::sqrt(spread.covariance);
  else
    result.largest_std = std::sqrt(spread.covariance.diagonal().maxCoeff());

  std::vector<std::unique_ptr<uq::PointSetBackend>> backends;
  for (int n = 1; n <= s.mpcm_max_points; ++n)
    backends.push_back(std::make_unique<uq::MpcmBackend>(uq::MpcmOptions{{n, n}}));
  backends.push_back(std::make_unique<uq::MpcmOffdBackend>());
  backends.push_back(std::make_unique<uq::UnscentedBackend>());
  uq::UnscentedOptions merwe;
  merwe.scheme = uq::SigmaPointScheme::kMerwe;
  backends.push_back(std::make_unique<uq::UnscentedBackend>(merwe));
  for (int level = 1; level <= s.smolyak_max_level; ++level)
    backends.push_back(
        std::make_unique<uq::SmolyakBackend>(uq::SmolyakOptions{level, uq::SmolyakGrowth::kLinear}));
  for (int k = 4; k <= s.sobol_max_exponent; k += 2)
    backends.push_back(std::make_unique<uq::SobolBackend>(
        uq::SobolOptions{Eigen::Index{1} << k, std::uint64_t(s.seed), true}));
  Eigen::Index samples = 1;
  for (int k = 1; k <= s.monte_carlo_max_exponent; ++k)
    backends.push_back(
        std::make_unique<uq::MonteCarloBackend>(uq::MonteCarloOptions{samples *= 10, std::uint64_t(s.seed)}));
  for (const auto& backend : backends)
    result.rows.push_back(uq::compare_backend(g, joint, *backend, reference));

  for (int t = 0; t < 2; ++t)
    for (int n = 1; n <= 40 && result.mpcm_points_for[t] == 0; ++n)
      if ((mean_of(n) - reference).cwiseAbs().maxCoeff() <= kTargets[t])
        result.mpcm_points_for[t] = n;
  return result;
}

model::LinkLookAhead paper_link(int steps) {
  model::LinkLookAhead setting;  // PAPER-NOTES defaults: 40 m apart, theta_env 0.3 and -0.2 rad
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

}  // namespace

std::vector<MappingResult> compare_backends(const CompareSettings& s) {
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
  return results;
}

std::string comparison_csv(const std::vector<MappingResult>& results) {
  std::ostringstream out;
  out << "mapping,backend,evaluations,absolute_error,seconds\n";
  for (const MappingResult& r : results)
    for (const uq::ComparisonRow& row : r.rows)
      out << r.mapping << "," << row.backend << "," << row.evaluations << ","
          << number_text(row.absolute_error) << "," << number_text(row.seconds) << "\n";
  return out.str();
}

std::string comparison_markdown(const std::vector<MappingResult>& results, const CompareSettings& s) {
  std::ostringstream out;
  out << "# Uncertainty backends on the paper's mappings\n\n"
      << "Inputs: speed " << s.speed << ", curvature " << s.curvature << "; N = " << s.steps << ", seed "
      << s.seed
      << ". Error: largest absolute error over the outputs against the 60x60 Gauss rule (checked against "
         "40x40 to "
         "12 significant digits). Time: generate + evaluate.\n\n";
  out << "## Evaluations for the same error: MPCM against Monte Carlo\n\n"
      << "Monte Carlo needs M = (s / e)^2 samples for a root-mean-square error e (s: the largest standard "
         "deviation "
         "of the outputs, from the reference rule); MPCM needs the n x n rule of the smallest n within e.\n\n"
      << "| mapping | s | MPCM evals (1e-3) | MC evals (1e-3) | ratio | MPCM evals (1e-6) | MC evals (1e-6) "
         "| ratio |\n"
      << "|---|---|---|---|---|---|---|---|\n";
  for (const MappingResult& r : results) {
    out << "| " << r.mapping << " | " << number_text(r.largest_std);
    for (int t = 0; t < 2; ++t) {
      const double monte_carlo = std::ceil(std::pow(r.largest_std / kTargets[t], 2));
      const int n = r.mpcm_points_for[t];
      if (n == 0) {
        out << " | > 1600 | " << number_text(monte_carlo) << " | - ";
        continue;
      }
      out << " | " << n * n << " | " << number_text(monte_carlo) << " | "
          << number_text(std::round(monte_carlo / (n * n)));
    }
    out << " |\n";
  }
  for (const MappingResult& r : results) {
    out << "\n## " << r.mapping
        << "\n\n| backend | evaluations | absolute error | time (us) |\n|---|---|---|---|\n";
    for (const uq::ComparisonRow& row : r.rows)
      out << "| " << row.backend << " | " << row.evaluations << " | " << number_text(row.absolute_error)
          << " | " << number_text(std::round(row.seconds * 1e8) / 100.0) << " |\n";
  }
  return out.str();
}

}  // namespace acda::app

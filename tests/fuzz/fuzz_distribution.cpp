// libFuzzer target of the distribution specs users type (`acda uq rule --dist normal:0,0.01`, and the speed
// and curvature keys of `acda uq compare --config`): text -> uq::parse_distribution -> Gauss rules of 1, 5
// and 12 points, as `acda uq rule` makes them. Whatever the text, the result is a rule of finite nodes and
// weights summing to 1, or an acda::InvalidArgument; a crash, a sanitizer report, another exception or a
// silent NaN is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "acda/error.hpp"
#include "acda/uq/distributions.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/recurrence.hpp"

namespace {

[[noreturn]] void finding(const std::string& spec, const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_distribution: --dist '%s': %s %s\n", spec.c_str(), what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string spec(reinterpret_cast<const char*>(data), size);
  try {
    const auto distribution = acda::uq::parse_distribution("--dist", spec);
    (void)distribution->describe();
    for (const int points : {1, 5, 12}) {
      acda::uq::require_point_count("--points", points);
      const acda::uq::GaussRule rule = acda::uq::gauss_rule(*distribution, points);
      if (rule.size() != points || !rule.nodes.allFinite() || !rule.weights.allFinite() ||
          !(std::abs(rule.weights.sum() - 1.0) < 1e-9))
        finding(spec, "gave a rule that is not",
                std::to_string(points) + " finite points of weights summing to 1");
    }
  } catch (const acda::InvalidArgument&) {
    return 0;  // bad input, rejected as it must be
  } catch (const std::exception& error) {
    finding(spec, "threw something other than acda::InvalidArgument:", error.what());
  }
  return 0;
}

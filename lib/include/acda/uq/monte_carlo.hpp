#pragma once
// Monte Carlo: independent draws of the joint, equal weights 1/M. Its estimates carry a standard error
// (expectation.hpp moments()).
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "acda/random.hpp"
#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// The options of Monte Carlo (MonteCarloBackend).
struct MonteCarloOptions {
  Eigen::Index sample_count = 1000;  ///< M, [1, 10^9]
  std::uint64_t seed = 1;            ///< generate() draws from make_stream(seed, 0)
  /// Throws acda::InvalidArgument unless sample_count is in [1, 10^9].
  void validate() const;
};

/// Monte Carlo: M independent draws of equal weight 1 / M.
class MonteCarloBackend final : public PointSetBackend {
 public:
  /// Validates `options`.
  explicit MonteCarloBackend(MonteCarloOptions options = {});
  std::string name() const override;
  /// M draws from the caller's generator (for repeated, independent sets from one stream).
  WeightedPoints draw(const JointDistribution& joint, Rng& rng) const;

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string& details) const override;

 private:
  MonteCarloOptions options_;
};

}  // namespace acda::uq

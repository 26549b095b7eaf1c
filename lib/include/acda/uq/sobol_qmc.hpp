#pragma once
// Randomised quasi-Monte Carlo: Boost.Random's Sobol sequence (the zero point prepended, so that the first
// 2^m points form a (t, m, s)-net), randomised by a seeded random digital shift (XOR of each coordinate
// with a random 64-bit word, which keeps the net property), mapped to the joint by each marginal's
// quantile. Equal weights. Best with point_count a power of two.
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// The options of quasi-Monte Carlo on Sobol points (SobolBackend).
struct SobolOptions {
  Eigen::Index point_count = 1024;  ///< [1, 2^31]
  std::uint64_t seed = 1;           ///< of the digital shift
  bool random_shift = true;         ///< false: the plain sequence (points at dyadic rationals)
  /// Throws acda::InvalidArgument unless point_count is in [1, 2^31].
  void validate() const;
};

/// The largest number of inputs the Sobol tables support.
int sobol_max_dimension();

/// Quasi-Monte Carlo: Sobol points (optionally digitally shifted) mapped through each input's quantile.
class SobolBackend final : public PointSetBackend {
 public:
  /// Validates `options`.
  explicit SobolBackend(SobolOptions options = {});
  std::string name() const override;

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string& details) const override;

 private:
  SobolOptions options_;
};

}  // namespace acda::uq

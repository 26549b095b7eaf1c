#pragma once
// Smolyak sparse grid on the inputs' Gauss rules (combination technique):
//   A(L, m) = sum_{L <= |i| <= L + m - 1} (-1)^(L + m - 1 - |i|) C(m - 1, L + m - 1 - |i|) (x)_k U^{i_k},
// with i_k >= 1 and U^i the Gauss rule of n(i) points; coincident points are merged. Exact for every
// monomial prod a_k^{d_k} for which some i with |i| = L + m - 1 has d_k <= 2 n(i_k) - 1 for all k.
// Weights may be negative.
#include <string>

#include <Eigen/Core>

#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// How many points the one-dimensional rule of level i has.
enum class SmolyakGrowth {
  kLinear,  ///< n(i) = i
  kOdd,     ///< n(i) = 2 i - 1
};

/// The options of the Smolyak sparse grid (SmolyakBackend).
struct SmolyakOptions {
  int level = 3;                                  ///< L: level 1 is the one-point rule at the mean; [1, 20]
  SmolyakGrowth growth = SmolyakGrowth::kLinear;  ///< n(i)
  /// Throws acda::InvalidArgument "smolyak.level" unless level is in [1, 20].
  void validate() const;
  /// n(i).
  int points_of_level(int i) const { return growth == SmolyakGrowth::kLinear ? i : 2 * i - 1; }
};

/// The Smolyak sparse grid of Gauss rules (see the header's comment); weights may be negative.
class SmolyakBackend final : public PointSetBackend {
 public:
  /// Validates `options`.
  explicit SmolyakBackend(SmolyakOptions options = {});
  std::string name() const override;

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string& details) const override;

 private:
  SmolyakOptions options_;
};

}  // namespace acda::uq

#pragma once
// MPCM-OFFD (papers/liu2020/README.md "MPCM"; the authors' MPCMOFFD.m): 2 points per input (its 2-point Gauss
// nodes) placed on a two-level orthogonal fractional factorial design of resolution 2 tau + 1, tau the
// highest interaction order kept, with 2^k runs, k >= ceil(log2 sum_{i<=tau} C(m, i)). The mean is the
// constant coefficient of the least-squares fit in the basis of interactions of order <= tau (one linear
// orthonormal polynomial per input), so it is a weighted point set: w = X (X^T X)^-1 e_0. Exact when G
// is a sum of interactions of at most tau inputs, each of degree <= 3. Falls back to the full 2^m design
// when m < 3 or tau > ceil(m/2) - 1.
#include <string>

#include <Eigen/Core>

#include "acda/uq/point_set.hpp"

namespace acda::uq {

/// The options of MPCM-OFFD (MpcmOffdBackend).
struct MpcmOffdOptions {
  int interaction_order = 1;  ///< tau, [1, 16]
  /// Throws acda::InvalidArgument unless interaction_order is in [1, 16].
  void validate() const;
};

/// A two-level design: runs x factors, entries -1 or +1.
struct TwoLevelDesign {
  Eigen::MatrixXi levels;  ///< runs x factors
  bool full = false;       ///< the full 2^m factorial
};

/// The design of MPCM-OFFD for `factors` inputs and interaction order tau: generators chosen so that every
/// interaction of order <= tau is orthogonal to every other of order <= tau (resolution >= 2 tau + 1).
TwoLevelDesign fractional_factorial_design(int factors, int interaction_order);

/// MPCM on an orthogonal fractional factorial design (see the header's comment).
class MpcmOffdBackend final : public PointSetBackend {
 public:
  /// Validates `options`.
  explicit MpcmOffdBackend(MpcmOffdOptions options = {});
  std::string name() const override;

 protected:
  WeightedPoints build(const JointDistribution& joint, std::string& details) const override;

 private:
  MpcmOffdOptions options_;
};

}  // namespace acda::uq

#pragma once
// Independent uncertain inputs: the joint distribution is the product of its marginals.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "acda/uq/distribution.hpp"

namespace acda::uq {

/// Independent uncertain inputs: the product of their marginals.
class JointDistribution {
 public:
  /// At least one marginal, none null (acda::InvalidArgument otherwise). `names` (optional, one per
  /// marginal) label the inputs in reports; they default to "x0", "x1", ...
  explicit JointDistribution(std::vector<std::shared_ptr<const Distribution>> marginals,
                             std::vector<std::string> names = {});

  /// The number of inputs.
  Eigen::Index dimension() const { return static_cast<Eigen::Index>(marginals_.size()); }
  /// The marginal of `input`, in [0, dimension()) (not checked).
  const Distribution& marginal(Eigen::Index input) const { return *marginals_[static_cast<size_t>(input)]; }
  /// The label of `input`, in [0, dimension()) (not checked).
  const std::string& name(Eigen::Index input) const { return names_[static_cast<size_t>(input)]; }
  /// Every marginal, in input order.
  const std::vector<std::shared_ptr<const Distribution>>& marginals() const { return marginals_; }
  /// Every label, in input order.
  const std::vector<std::string>& names() const { return names_; }
  /// The marginals' means.
  Eigen::VectorXd mean() const;
  /// Diagonal: the inputs are independent.
  Eigen::MatrixXd covariance() const;

 private:
  std::vector<std::shared_ptr<const Distribution>> marginals_;
  std::vector<std::string> names_;
};

}  // namespace acda::uq

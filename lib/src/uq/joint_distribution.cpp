#include "acda/uq/joint_distribution.hpp"

#include <utility>

#include "acda/error.hpp"

namespace acda::uq {

JointDistribution::JointDistribution(std::vector<std::shared_ptr<const Distribution>> marginals,
                                     std::vector<std::string> names)
    : marginals_(std::move(marginals)), names_(std::move(names)) {
  if (marginals_.empty())
    throw InvalidArgument("joint.marginals", "0 inputs", "must hold at least one distribution");
  for (size_t i = 0; i < marginals_.size(); ++i)
    if (!marginals_[i])
      throw InvalidArgument("joint.marginals[" + std::to_string(i) + "]", "null", "must be a distribution");
  if (names_.empty())
    for (size_t i = 0; i < marginals_.size(); ++i)
      names_.push_back("x" + std::to_string(i));
  if (names_.size() != marginals_.size())
    throw InvalidArgument("joint.names", std::to_string(names_.size()) + " names",
                          "must name each of the " + std::to_string(marginals_.size()) + " inputs");
}

Eigen::VectorXd JointDistribution::mean() const {
  Eigen::VectorXd m(dimension());
  for (Eigen::Index i = 0; i < dimension(); ++i)
    m[i] = marginal(i).mean();
  return m;
}

Eigen::MatrixXd JointDistribution::covariance() const {
  Eigen::VectorXd v(dimension());
  for (Eigen::Index i = 0; i < dimension(); ++i)
    v[i] = marginal(i).variance();
  return v.asDiagonal();
}

}  // namespace acda::uq

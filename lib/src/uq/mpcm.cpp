#include "acda/uq/mpcm.hpp"

#include <string>

#include "acda/error.hpp"

namespace acda::uq {

void MpcmOptions::validate(Eigen::Index dimension) const {
  require_point_count("mpcm.default_points", default_points);
  if (!points_per_input.empty() && static_cast<Eigen::Index>(points_per_input.size()) != dimension)
    throw InvalidArgument("mpcm.points_per_input", std::to_string(points_per_input.size()) + " sizes",
                          "must give one size per input (" + std::to_string(dimension) + ") or none");
  for (size_t i = 0; i < points_per_input.size(); ++i)
    require_point_count(("mpcm.points_per_input[" + std::to_string(i) + "]").c_str(), points_per_input[i]);
}

std::vector<int> MpcmOptions::sizes(Eigen::Index dimension) const {
  validate(dimension);
  return points_per_input.empty() ? std::vector<int>(static_cast<size_t>(dimension), default_points)
                                  : points_per_input;
}

std::vector<GaussRule> marginal_rules(const JointDistribution& joint,
                                      const std::vector<int>& points_per_input) {
  std::vector<GaussRule> rules;
  for (Eigen::Index i = 0; i < joint.dimension(); ++i)
    rules.push_back(gauss_rule(joint.marginal(i), points_per_input[static_cast<size_t>(i)]));
  return rules;
}

WeightedPoints tensor_product(const std::vector<GaussRule>& rules) {
  const auto dimension = static_cast<Eigen::Index>(rules.size());
  Eigen::Index count = 1;
  for (const GaussRule& rule : rules)
    count *= rule.size();
  WeightedPoints set{Eigen::MatrixXd(dimension, count), Eigen::VectorXd::Ones(count), {}, false};
  for (Eigen::Index j = 0; j < count; ++j) {
    Eigen::Index rest = j;
    for (Eigen::Index i = 0; i < dimension; ++i) {
      const GaussRule& rule = rules[static_cast<size_t>(i)];
      const Eigen::Index k = rest % rule.size();
      rest /= rule.size();
      set.points(i, j) = rule.nodes[k];
      set.weights[j] *= rule.weights[k];
    }
  }
  return set;
}

TensorGaussGrid::TensorGaussGrid(const JointDistribution& joint, const MpcmOptions& options)
    : sizes_(options.sizes(joint.dimension())) {
  for (Eigen::Index i = 0; i < joint.dimension(); ++i) {
    recurrences_.push_back(joint.marginal(i).recurrence(sizes_[static_cast<size_t>(i)]));
    rules_.push_back(golub_welsch(recurrences_.back()));
  }
  points_ = tensor_product(rules_);
}

std::vector<int> TensorGaussGrid::multi_index(Eigen::Index index) const {
  std::vector<int> k(sizes_.size());
  for (size_t i = 0; i < sizes_.size(); ++i) {
    k[i] = static_cast<int>(index % sizes_[i]);
    index /= sizes_[i];
  }
  return k;
}

MpcmBackend::MpcmBackend(MpcmOptions options) : options_(std::move(options)) {
  require_point_count("mpcm.default_points", options_.default_points);
}

std::string MpcmBackend::name() const {
  std::string text = "mpcm ";
  if (options_.points_per_input.empty())
    return text + std::to_string(options_.default_points) + " per input";
  for (size_t i = 0; i < options_.points_per_input.size(); ++i)
    text += (i ? "x" : "") + std::to_string(options_.points_per_input[i]);
  return text;
}

WeightedPoints MpcmBackend::build(const JointDistribution& joint, std::string& details) const {
  TensorGaussGrid grid(joint, options_);
  details = "tensor Gauss grid of";
  for (Eigen::Index i = 0; i < joint.dimension(); ++i)
    details += " " + std::to_string(grid.sizes()[static_cast<size_t>(i)]) + " (" +
               joint.marginal(i).describe() + ")";
  return grid.points();
}

}  // namespace acda::uq

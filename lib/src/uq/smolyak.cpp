#include "acda/uq/smolyak.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "acda/error.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::uq {

void SmolyakOptions::validate() const {
  if (level < 1 || level > 20)
    throw InvalidArgument("smolyak.level", std::to_string(level), "must be in [1, 20]");
}

namespace {
double binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i)
    c = c * (n - k + i) / i;
  return c;
}

/// Calls visit(i) for every multi-index i >= 1 with lowest <= |i| <= highest.
void for_each_level_index(int dimension, int lowest, int highest,
                          const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> index(static_cast<size_t>(dimension), 1);
  std::function<void(int, int)> descend = [&](int input, int sum) {
    if (input == dimension) {
      if (sum >= lowest)
        visit(index);
      return;
    }
    const int remaining = dimension - input - 1;  // each later input takes at least 1
    for (int i = 1; sum + i + remaining <= highest; ++i) {
      index[static_cast<size_t>(input)] = i;
      descend(input + 1, sum + i);
    }
  };
  descend(0, 0);
}

/// Nodes equal to rounding (the centre of symmetric rules of different sizes) become one value, so that
/// coincident points merge exactly.
class CanonicalNodes {
 public:
  explicit CanonicalNodes(double scale) : tolerance_(1e-13 * scale) {}
  double operator()(double x) {
    for (double known : nodes_)
      if (std::abs(known - x) <= tolerance_)
        return known;
    nodes_.push_back(x);
    return x;
  }

 private:
  double tolerance_;
  std::vector<double> nodes_;
};
}  // namespace

SmolyakBackend::SmolyakBackend(SmolyakOptions options) : options_(options) {
  options_.validate();
}

std::string SmolyakBackend::name() const {
  return "smolyak level " + std::to_string(options_.level) +
         (options_.growth == SmolyakGrowth::kLinear ? "" : " (odd growth)");
}

WeightedPoints SmolyakBackend::build(const JointDistribution& joint, std::string& details) const {
  const int m = static_cast<int>(joint.dimension()), top = options_.level + m - 1;
  std::vector<std::vector<GaussRule>> rules(static_cast<size_t>(m));  // rules[input][level - 1]
  std::vector<CanonicalNodes> canonical;
  for (int k = 0; k < m; ++k) {
    canonical.emplace_back(std::abs(joint.marginal(k).mean()) + std::sqrt(joint.marginal(k).variance()));
    for (int i = 1; i <= options_.level; ++i) {
      GaussRule rule = gauss_rule(joint.marginal(k), options_.points_of_level(i));
      for (Eigen::Index j = 0; j < rule.size(); ++j)
        rule.nodes[j] = canonical.back()(rule.nodes[j]);
      rules[static_cast<size_t>(k)].push_back(std::move(rule));
    }
  }
  std::map<std::vector<double>, double> merged;
  Eigen::Index terms = 0, unmerged = 0;
  for_each_level_index(m, options_.level, top, [&](const std::vector<int>& index) {
    int sum = 0;
    std::vector<GaussRule> factors;
    for (int k = 0; k < m; ++k) {
      sum += index[static_cast<size_t>(k)];
      factors.push_back(
          rules[static_cast<size_t>(k)][static_cast<size_t>(index[static_cast<size_t>(k)] - 1)]);
    }
    const double coefficient = ((top - sum) % 2 ? -1.0 : 1.0) * binomial(m - 1, top - sum);
    const WeightedPoints product = tensor_product(factors);
    for (Eigen::Index j = 0; j < product.size(); ++j) {
      const Eigen::VectorXd point = product.points.col(j);
      merged[std::vector<double>(point.data(), point.data() + m)] += coefficient * product.weights[j];
    }
    ++terms;
    unmerged += product.size();
  });
  WeightedPoints set{Eigen::MatrixXd(m, static_cast<Eigen::Index>(merged.size())),
                     Eigen::VectorXd(static_cast<Eigen::Index>(merged.size())),
                     {},
                     false};
  Eigen::Index j = 0, negative = 0;
  for (const auto& [point, weight] : merged) {
    set.points.col(j) = Eigen::Map<const Eigen::VectorXd>(point.data(), m);
    set.weights[j++] = weight;
    negative += weight < 0.0;
  }
  details = std::to_string(terms) + " tensor rules, " + std::to_string(unmerged) + " points merged to " +
            std::to_string(set.size()) + ", " + std::to_string(negative) + " negative weights";
  return set;
}

}  // namespace acda::uq

#include "acda/uq/mpcm_offd.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "acda/error.hpp"
#include "acda/uq/gauss_rule.hpp"
#include "acda/uq/mpcm.hpp"

namespace acda::uq {

void MpcmOffdOptions::validate() const {
  if (interaction_order < 1 || interaction_order > 16)
    throw InvalidArgument("mpcm_offd.interaction_order", std::to_string(interaction_order),
                          "must be in [1, 16]");
}

namespace {
constexpr int kMaxFactors = 24;

double binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i)
    c = c * (n - k + i) / i;
  return c;
}

/// Columns (masks over k base factors) for `factors` factors such that no XOR of <= 2 tau of them
/// vanishes: every set of <= 2 tau columns is independent, i.e. resolution >= 2 tau + 1. Greedy; empty
/// when it finds no such set with k base factors.
std::vector<std::uint32_t> generators(int factors, int base, int tau) {
  std::vector<std::uint32_t> columns;
  for (int b = 0; b < base; ++b)
    columns.push_back(std::uint32_t{1} << b);
  const std::uint32_t size = std::uint32_t{1} << base;
  // reachable[r][v]: v is the XOR of at most r of the chosen columns (r < 2 tau).
  std::vector<std::vector<char>> reachable(static_cast<size_t>(2 * tau), std::vector<char>(size, 0));
  auto add = [&](std::uint32_t column) {
    for (int r = 2 * tau - 1; r >= 1; --r)
      for (std::uint32_t v = 0; v < size; ++v)
        if (reachable[static_cast<size_t>(r - 1)][v])
          reachable[static_cast<size_t>(r)][v ^ column] = 1;
  };
  for (auto& level : reachable)
    level[0] = 1;
  for (std::uint32_t column : columns)
    add(column);
  for (std::uint32_t candidate = size - 1; candidate > 0 && static_cast<int>(columns.size()) < factors;
       --candidate) {
    if (std::popcount(candidate) < 2 * tau || reachable[static_cast<size_t>(2 * tau - 1)][candidate])
      continue;
    columns.push_back(candidate);
    add(candidate);
  }
  if (static_cast<int>(columns.size()) < factors)
    columns.clear();
  return columns;
}

TwoLevelDesign design_from_columns(const std::vector<std::uint32_t>& columns, int base, bool full) {
  const Eigen::Index runs = Eigen::Index{1} << base;
  TwoLevelDesign design{Eigen::MatrixXi(runs, static_cast<Eigen::Index>(columns.size())), full};
  for (Eigen::Index run = 0; run < runs; ++run)
    for (size_t f = 0; f < columns.size(); ++f)
      design.levels(run, static_cast<Eigen::Index>(f)) =
          (std::popcount(static_cast<std::uint32_t>(run) & columns[f]) % 2) ? 1 : -1;
  return design;
}

/// All subsets of {0..factors-1} of size <= order, as bit masks, the empty set first.
std::vector<std::uint32_t> interactions(int factors, int order) {
  std::vector<std::uint32_t> subsets;
  for (std::uint32_t mask = 0; mask < (std::uint32_t{1} << factors); ++mask)
    if (std::popcount(mask) <= order)
      subsets.push_back(mask);
  return subsets;
}

bool falls_back_to_full(int factors, int tau) {
  return factors < 3 || tau > (factors + 1) / 2 - 1;
}
}  // namespace

TwoLevelDesign fractional_factorial_design(int factors, int interaction_order) {
  if (factors < 1 || factors > kMaxFactors)
    throw InvalidArgument("mpcm_offd.inputs", std::to_string(factors),
                          "must be in [1, " + std::to_string(kMaxFactors) + "]");
  MpcmOffdOptions{interaction_order}.validate();
  std::vector<std::uint32_t> identity;
  for (int f = 0; f < factors; ++f)
    identity.push_back(std::uint32_t{1} << f);
  if (falls_back_to_full(factors, interaction_order))
    return design_from_columns(identity, factors, true);
  double terms = 0.0;
  for (int i = 0; i <= interaction_order; ++i)
    terms += binomial(factors, i);
  for (int base = static_cast<int>(std::ceil(std::log2(terms))); base < factors; ++base) {
    const std::vector<std::uint32_t> columns = generators(factors, base, interaction_order);
    if (!columns.empty())
      return design_from_columns(columns, base, false);
  }
  return design_from_columns(identity, factors, true);
}

MpcmOffdBackend::MpcmOffdBackend(MpcmOffdOptions options) : options_(options) {
  options_.validate();
}

std::string MpcmOffdBackend::name() const {
  return "mpcm-offd order " + std::to_string(options_.interaction_order);
}

WeightedPoints MpcmOffdBackend::build(const JointDistribution& joint, std::string& details) const {
  const int factors = static_cast<int>(joint.dimension());
  const TwoLevelDesign design = fractional_factorial_design(factors, options_.interaction_order);
  const int order = design.full ? factors : options_.interaction_order;
  const std::vector<std::uint32_t> basis = interactions(factors, order);
  const Eigen::Index runs = design.levels.rows();

  WeightedPoints set{Eigen::MatrixXd(factors, runs), Eigen::VectorXd(runs), {}, false};
  Eigen::MatrixXd linear(factors, runs);  // p_1 of each input at its level of each run
  for (int i = 0; i < factors; ++i) {
    const RecurrenceCoefficients recurrence = joint.marginal(i).recurrence(2);
    const GaussRule rule = golub_welsch(recurrence);
    for (Eigen::Index run = 0; run < runs; ++run) {
      const double x = rule.nodes[design.levels(run, i) < 0 ? 0 : 1];
      set.points(i, run) = x;
      linear(i, run) = (x - recurrence.alpha[0]) / std::sqrt(recurrence.beta[1]);
    }
  }
  Eigen::MatrixXd regressors = Eigen::MatrixXd::Ones(runs, static_cast<Eigen::Index>(basis.size()));
  for (size_t b = 0; b < basis.size(); ++b)
    for (int i = 0; i < factors; ++i)
      if (basis[b] >> i & 1u)
        regressors.col(static_cast<Eigen::Index>(b)).array() *= linear.row(i).transpose().array();
  if (Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(regressors).rank() < regressors.cols())
    throw NumericalFailure(
        "mpcm-offd: the design does not separate the interactions (rank-deficient regressors)");
  // The constant coefficient of the least-squares fit, e_0^T (X^T X)^-1 X^T y, as weights on y.
  const Eigen::VectorXd first = Eigen::VectorXd::Unit(regressors.cols(), 0);
  set.weights = regressors * (regressors.transpose() * regressors).ldlt().solve(first);
  details = std::to_string(runs) + " runs of a two-level " +
            (design.full ? "full factorial" : "fractional factorial") + " design, " +
            std::to_string(basis.size()) + " interactions of order <= " + std::to_string(order);
  return set;
}

}  // namespace acda::uq

#include "acda/uq/monte_carlo.hpp"

#include <string>

#include "acda/error.hpp"

namespace acda::uq {

void MonteCarloOptions::validate() const {
  if (sample_count < 1 || sample_count > 1'000'000'000)
    throw InvalidArgument("monte_carlo.sample_count", std::to_string(sample_count), "must be in [1, 10^9]");
}

MonteCarloBackend::MonteCarloBackend(MonteCarloOptions options) : options_(options) {
  options_.validate();
}

std::string MonteCarloBackend::name() const {
  return "monte-carlo " + std::to_string(options_.sample_count);
}

WeightedPoints MonteCarloBackend::draw(const JointDistribution& joint, Rng& rng) const {
  const Eigen::Index count = options_.sample_count;
  WeightedPoints set{
      Eigen::MatrixXd(joint.dimension(), count), Eigen::VectorXd::Constant(count, 1.0 / count), {}, true};
  for (Eigen::Index i = 0; i < joint.dimension(); ++i)
    joint.marginal(i).sample(rng, set.points.row(i));
  return set;
}

WeightedPoints MonteCarloBackend::build(const JointDistribution& joint, std::string& details) const {
  details = "seed " + std::to_string(options_.seed);
  Rng rng = make_stream(options_.seed, 0);
  return draw(joint, rng);
}

}  // namespace acda::uq

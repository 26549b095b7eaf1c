#pragma once
// Systematic resampling over a particle cloud stored one particle per column (private to lib/src/estimation;
// the particle filters' shared step).
#include <Eigen/Core>
#include <boost/random/uniform_01.hpp>

#include "acda/random.hpp"

namespace acda::estimation::detail {

/// Replaces the columns of `particles` by copies drawn from the normalised `weights` (one per column): one
/// uniform offset from `rng` in [0, 1 / count), count evenly spaced pointers into the cumulative weights.
/// `copies` (the particles' shape) receives them and is swapped in.
template <class Particles>
void systematic_resample(Particles& particles, Particles& copies, const Eigen::VectorXd& weights, Rng& rng) {
  const Eigen::Index count = particles.cols();
  boost::random::uniform_01<double> uniform;
  const double spacing = 1.0 / static_cast<double>(count);
  const double offset = uniform(rng) * spacing;
  double cumulative = weights[0];
  Eigen::Index source = 0;
  for (Eigen::Index i = 0; i < count; ++i) {
    const double pointer = offset + static_cast<double>(i) * spacing;
    while (pointer > cumulative && source < count - 1)
      cumulative += weights[++source];
    copies.col(i) = particles.col(source);
  }
  particles.swap(copies);
}

}  // namespace acda::estimation::detail

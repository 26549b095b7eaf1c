#pragma once
// The paper's uncertain maneuver (Table III): speed v ~ U[10, 15] m/s, curvature kappa ~ N(0, 0.01^2) 1/m,
// and exact moments to test against.
#include <cmath>
#include <memory>

#include "acda/uq/distributions.hpp"
#include "acda/uq/joint_distribution.hpp"

namespace acda::uq::testing {

inline JointDistribution paper_maneuver() {
  return JointDistribution({std::make_shared<Uniform>(10.0, 15.0), std::make_shared<Normal>(0.0, 0.01)},
                           {"speed", "curvature"});
}

/// E[v^a] for v ~ U[lo, hi].
inline double uniform_moment(double lo, double hi, int a) {
  return (std::pow(hi, a + 1) - std::pow(lo, a + 1)) / ((a + 1) * (hi - lo));
}

/// E[w^b] for w ~ N(0, sigma^2): sigma^b (b - 1)!! for even b, 0 for odd b.
inline double centred_normal_moment(double sigma, int b) {
  if (b % 2)
    return 0.0;
  double m = 1.0;
  for (int k = b - 1; k > 1; k -= 2)
    m *= k;
  return m * std::pow(sigma, b);
}

}  // namespace acda::uq::testing

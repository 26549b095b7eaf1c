#pragma once
// The draws of a random-switching schedule (private to lib/src/model): the horizontal maneuvers of
// mobility.cpp and the climb rates of vertical_mobility.cpp switch the same way (eq. 1).
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <boost/random/exponential_distribution.hpp>

#include "acda/random.hpp"
#include "acda/uq/distribution.hpp"

namespace acda::model::detail {

/// One draw of `pdf`.
inline double draw_one(const uq::Distribution& pdf, Rng& rng) {
  double value = 0.0;
  Eigen::Map<Eigen::RowVectorXd> row(&value, 1);
  pdf.sample(rng, row);
  return value;
}

/// values[k] for the steps k = 0..steps-1 of the grid t = k step_s: switching times drawn in continuous time
/// from Exp(rate) (rate 0: none), a new value `draw(rng)` at each, a step taking the value in force at its
/// start; switched[k] != 0 where one starts at step k (never at k = 0). The first value is drawn first, then
/// each duration after the value it ends.
template <class Value, class Draw>
void sample_switching(double rate, int steps, double step_s, Rng& rng, Draw draw, std::vector<Value>& values,
                      std::vector<char>& switched) {
  values.resize(static_cast<std::size_t>(steps > 0 ? steps : 0));
  switched.assign(values.size(), 0);
  if (steps <= 0)
    return;
  boost::random::exponential_distribution<double> duration(rate > 0.0 ? rate : 1.0);
  Value current = draw(rng);
  double next_switch_s = rate > 0.0 ? duration(rng) : INFINITY;
  for (int k = 0; k < steps; ++k) {
    const double time_s = k * step_s;
    bool any = false;
    // Every switch up to the start of step k draws a new value; the last one drawn is in force (eqs. 6-7).
    while (next_switch_s <= time_s) {
      current = draw(rng);
      next_switch_s += duration(rng);
      any = true;
    }
    values[static_cast<std::size_t>(k)] = current;
    switched[static_cast<std::size_t>(k)] = (any && k > 0) ? 1 : 0;
  }
}

}  // namespace acda::model::detail

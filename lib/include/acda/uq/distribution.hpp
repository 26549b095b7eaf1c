#pragma once
// One uncertain input: a probability distribution on the real line. Concrete families are in
// distributions.hpp; any other pdf is a PdfOnInterval. Every distribution can give the recurrence of
// its orthogonal polynomials (for Gauss rules), its quantile (for quasi-Monte Carlo) and samples.
#include <cstdint>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "acda/random.hpp"
#include "acda/uq/recurrence.hpp"

namespace acda::uq {

/// A writable row of a dimension x count point matrix: the values of one input at every point.
using InputRow = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

/// The interval a distribution lives on; either end may be infinite.
struct Support {
  double lower = -std::numeric_limits<double>::infinity();  ///< -inf: unbounded below.
  double upper = std::numeric_limits<double>::infinity();   ///< +inf: unbounded above.
};

/// One uncertain input: a probability distribution on the real line, with its orthogonal polynomials'
/// recurrence (for Gauss rules), its quantile (for quasi-Monte Carlo) and sampling.
class Distribution {
 public:
  virtual ~Distribution() = default;

  /// The family and parameters as the command line writes them, e.g. "uniform:10,15".
  virtual std::string describe() const = 0;
  /// The interval of its mass.
  virtual Support support() const = 0;
  /// The mean.
  virtual double mean() const = 0;
  /// The variance.
  virtual double variance() const = 0;
  /// The density at `x` (normalised; 0 outside the support).
  virtual double pdf(double x) const = 0;
  /// Inverse of the cdf for probability in (0, 1).
  virtual double quantile(double probability) const = 0;
  /// Fills `out` with independent draws from `rng`. The default is the quantile of uniform draws.
  virtual void sample(Rng& rng, InputRow out) const;
  /// Recurrence coefficients alpha_0..alpha_{count-1}, beta_0..beta_{count-1} (recurrence.hpp).
  virtual RecurrenceCoefficients recurrence(int count) const = 0;
};

/// A uniform draw in the open interval (0, 1) from 53 random bits of `rng`. (The bits fit a signed integer,
/// whose conversion is one instruction; an unsigned 64-bit one is a branch and several on x86-64.)
inline double open_unit_uniform(Rng& rng) {
  return (static_cast<double>(static_cast<std::int64_t>(rng() >> 11)) + 0.5) * 0x1.0p-53;
}

}  // namespace acda::uq

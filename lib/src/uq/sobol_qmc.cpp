#include "acda/uq/sobol_qmc.hpp"

#include <string>

#include <boost/random/sobol.hpp>

#include "acda/error.hpp"
#include "acda/random.hpp"

namespace acda::uq {

void SobolOptions::validate() const {
  if (point_count < 1 || point_count > (Eigen::Index{1} << 31))
    throw InvalidArgument("sobol.point_count", std::to_string(point_count), "must be in [1, 2^31]");
}

int sobol_max_dimension() {
  return static_cast<int>(boost::random::detail::qrng_tables::sobol::max_dimension);
}

SobolBackend::SobolBackend(SobolOptions options) : options_(options) {
  options_.validate();
}

std::string SobolBackend::name() const {
  return "sobol " + std::to_string(options_.point_count);
}

WeightedPoints SobolBackend::build(const JointDistribution& joint, std::string& details) const {
  const Eigen::Index dimension = joint.dimension(), count = options_.point_count;
  if (dimension > sobol_max_dimension())
    throw InvalidArgument("sobol.inputs", std::to_string(dimension),
                          "must be <= " + std::to_string(sobol_max_dimension()));
  std::vector<std::uint64_t> shift(static_cast<size_t>(dimension), 0);
  if (options_.random_shift) {
    Rng rng = make_stream(options_.seed, 0);
    for (auto& word : shift)
      word = rng();
  }
  boost::random::sobol sequence(static_cast<std::size_t>(dimension));
  WeightedPoints set{
      Eigen::MatrixXd(dimension, count), Eigen::VectorXd::Constant(count, 1.0 / count), {}, false};
  for (Eigen::Index j = 0; j < count; ++j)
    for (Eigen::Index i = 0; i < dimension; ++i) {
      // Boost's sequence starts after the zero point; the zero point comes first here.
      const std::uint64_t digits =
          (j == 0 ? 0 : static_cast<std::uint64_t>(sequence())) ^ shift[static_cast<size_t>(i)];
      const double u = (static_cast<double>(digits >> 11) + 0.5) * 0x1.0p-53;  // in (0, 1)
      set.points(i, j) = joint.marginal(i).quantile(u);
    }
  details =
      options_.random_shift ? "random digital shift, seed " + std::to_string(options_.seed) : "no shift";
  return set;
}

}  // namespace acda::uq

// The backend comparison on a Python callable: every backend named (the library's, yours registered from
// Python or C++) on the expectation of a vectorised callable over a joint distribution, against a reference
// mean, with the evaluations, the error and the cost of each (generate + the callable's call).
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <Eigen/Core>

#include "acda/error.hpp"
#include "acda/studies/backend_comparison.hpp"
#include "acda/uq/backend_registry.hpp"
#include "acda/uq/mpcm.hpp"
#include "bindings.hpp"
#include "python_expectation.hpp"
#include "study_tables.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

Eigen::VectorXd mean_vector(const uq::WeightedPoints& set, const py::function& f) {
  const py::object mean = python_expectation(set, f);
  if (py::isinstance<py::float_>(mean))
    return Eigen::VectorXd::Constant(1, mean.cast<double>());
  return mean.cast<Eigen::VectorXd>();
}

/// The tensor Gauss rule of n points per input, n the largest up to 60 with n^d <= 10^5, checked against the
/// rule of 2n/3 points per input to 12 significant digits.
Eigen::VectorXd gauss_reference(const py::function& f, const uq::JointDistribution& joint) {
  const Eigen::Index d = joint.dimension();
  const int n =
      static_cast<int>(std::min(60.0, std::floor(std::pow(1e5, 1.0 / static_cast<double>(d)) + 1e-9)));
  const auto mean_of = [&](int points) {
    uq::MpcmOptions options;
    options.default_points = points;
    return mean_vector(uq::MpcmBackend(options).generate(joint), f);
  };
  const Eigen::VectorXd reference = mean_of(n), check = mean_of(std::max(1, 2 * n / 3));
  const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
  if ((reference - check).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw InvalidArgument("reference", "the " + std::to_string(n) + "-point-per-input Gauss rule's mean",
                          "differs from the " + std::to_string(2 * n / 3) +
                              "-point rule's beyond 12 significant digits: give the reference");
  return reference;
}

py::dict compare(const py::function& f, const uq::JointDistribution& joint,
                 const std::vector<std::pair<std::string, Eigen::Index>>& names,
                 const std::optional<Eigen::VectorXd>& given, std::uint64_t seed, int replicates,
                 double min_seconds) {
  if (replicates < 1 || replicates > 1000)
    throw InvalidArgument("replicates", std::to_string(replicates), "must be in [1, 1000]");
  if (!(min_seconds >= 0.0) || !std::isfinite(min_seconds))
    throw InvalidArgument("min_seconds", std::to_string(min_seconds), "must be finite and >= 0");
  std::vector<studies::BackendChoice> backends;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string field = "backends[" + std::to_string(i) + "]";
    uq::make_backend(names[i].first, {names[i].second, seed, joint.dimension()}, field + ".name",
                     field + ".size");
    backends.push_back({names[i].first, names[i].second});
  }
  const Eigen::VectorXd reference = given ? *given : gauss_reference(f, joint);
  if (!reference.allFinite())
    throw InvalidArgument("reference", "a non-finite entry", "must be finite");
  studies::BackendComparisonSpec spec;
  spec.seed = seed;
  spec.replicates = replicates;
  const auto mean_of = [&f](const uq::WeightedPoints& set) {
    return std::pair<Eigen::VectorXd, Eigen::Index>(mean_vector(set, f), set.size());
  };
  std::vector<uq::ComparisonRow> rows;
  for (const studies::BackendChoice& choice : backends) {
    const auto run = [&](std::uint64_t s) {
      const auto backend = uq::make_backend(choice.name, {choice.size, s, joint.dimension()});
      return uq::compare_backend_on_sets(mean_of, joint, *backend, reference, min_seconds);
    };
    rows.push_back(studies::replicated_row(run, choice, joint, spec));
  }
  py::dict table = comparison_rows_arrays(rows, backends);
  table["reference"] = reference;
  return table;
}

}  // namespace

void bind_uq_compare(py::module_ uq) {
  uq.def(
      "compare", &compare, py::arg("f"), py::arg("joint"), py::arg("backends"),
      py::arg("reference") = py::none(), py::arg("seed") = 1, py::arg("replicates") = 1,
      py::arg("min_seconds") = 1e-2,
      "Every backend [(name, size)] on E[f(X)], X ~ joint, f vectorised as in expectation(): the "
      "evaluations, the largest absolute error against `reference` (None: a Gauss rule checked to 12 "
      "digits), the time of generate + f per run (repeated for at least min_seconds). A backend whose "
      "points depend on its seed runs `replicates` times (seeds seed, seed + 1, ...). Returns compare.csv's "
      "columns and 'reference'.");
}

}  // namespace acda::python

// The library's uncertainty backends as Python classes, each made with its own options (acda.uq.backend()
// makes any registered one by name and size).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "acda/error.hpp"
#include "acda/uq/monte_carlo.hpp"
#include "acda/uq/mpcm.hpp"
#include "acda/uq/mpcm_offd.hpp"
#include "acda/uq/smolyak.hpp"
#include "acda/uq/sobol_qmc.hpp"
#include "acda/uq/unscented.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace acda::python {
namespace {

template <class Backend>
using BackendClass = py::class_<Backend, uq::PointSetBackend, std::shared_ptr<Backend>>;

uq::SigmaPointScheme scheme_of(const std::string& scheme) {
  if (scheme == "julier")
    return uq::SigmaPointScheme::kJulier;
  if (scheme == "merwe")
    return uq::SigmaPointScheme::kMerwe;
  throw InvalidArgument("scheme", scheme, "must be \"julier\" or \"merwe\"");
}

}  // namespace

void bind_uq_backends(py::module_ uq) {
  BackendClass<uq::MpcmBackend>(
      uq, "MpcmBackend",
      "MPCM (the paper's Lemma 1): the tensor product of each input's Gauss rule of its own pdf, n_i points "
      "for input i; a polynomial of degree <= 2 n_i - 1 in each input has its exact mean.")
      .def(py::init([](std::vector<int> points_per_input, int default_points) {
             uq::MpcmOptions options{std::move(points_per_input), default_points};
             return std::make_shared<uq::MpcmBackend>(options);
           }),
           py::arg("points_per_input") = std::vector<int>{}, py::arg("default_points") = 5,
           "points_per_input: n_i per input (empty: default_points for every input), each in [1, 40].");
  BackendClass<uq::MpcmOffdBackend>(
      uq, "MpcmOffdBackend",
      "MPCM on an orthogonal fractional factorial design of two levels per input: every interaction of order "
      "<= interaction_order is orthogonal to every other.")
      .def(py::init(
               [](int order) { return std::make_shared<uq::MpcmOffdBackend>(uq::MpcmOffdOptions{order}); }),
           py::arg("interaction_order") = 1);
  BackendClass<uq::UnscentedBackend>(
      uq, "UnscentedBackend",
      "The unscented transform's 2n + 1 sigma points: Julier's (the paper's UKF, kappa = 3 - n) or the "
      "scaled set of van der Merwe (alpha, beta; kappa 0).")
      .def(py::init([](const std::string& scheme, std::optional<double> kappa, double alpha, double beta) {
             return std::make_shared<uq::UnscentedBackend>(
                 uq::UnscentedOptions{scheme_of(scheme), kappa, alpha, beta});
           }),
           py::arg("scheme") = "julier", py::arg("kappa") = py::none(), py::arg("alpha") = 1e-3,
           py::arg("beta") = 2.0);
  BackendClass<uq::SmolyakBackend>(
      uq, "SmolyakBackend",
      "The Smolyak sparse grid of Gauss rules (linear growth: level i uses i points per input); level 1 is "
      "the one point at the mean.")
      .def(py::init([](int level) {
             uq::SmolyakOptions options;
             options.level = level;
             return std::make_shared<uq::SmolyakBackend>(options);
           }),
           py::arg("level") = 3);
  BackendClass<uq::SobolBackend>(
      uq, "SobolBackend", "Quasi-Monte Carlo: the Sobol sequence, randomly shifted (seeded), equal weights.")
      .def(py::init([](Eigen::Index count, std::uint64_t seed, bool shift) {
             return std::make_shared<uq::SobolBackend>(uq::SobolOptions{count, seed, shift});
           }),
           py::arg("point_count") = 1024, py::arg("seed") = 1, py::arg("random_shift") = true);
  BackendClass<uq::MonteCarloBackend>(uq, "MonteCarloBackend",
                                      "Monte Carlo: independent draws from the seeded stream, equal weights.")
      .def(py::init([](Eigen::Index count, std::uint64_t seed) {
             return std::make_shared<uq::MonteCarloBackend>(uq::MonteCarloOptions{count, seed});
           }),
           py::arg("sample_count") = 1000, py::arg("seed") = 1);
}

}  // namespace acda::python
